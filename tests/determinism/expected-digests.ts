/**
 * The pinned digest of each determinism drive (src/sim/determinism-drives.ts), Box2D's
 * EXPECTED_HASH: every engine's test (node, QuickJS, Chromium, Firefox) compares with these.
 * Taken on Node 20 x64 at the commit that added them, and equal in every engine checked then.
 *
 * A change to the step that moves any number of the state by one ulp in any of these drives
 * changes its digest: re-pin only on purpose, say why in the commit, and keep the old digest in a
 * comment beside the new one, as tests/physics/baseline-hash.test.ts does.
 */
export const EXPECTED_DIGESTS: Readonly<Record<string, string>> = {
  'corvette-blend': '38e16550f634b68b',
  'dynamic-lecture': '3da4a649ae257c3f',
  kinematic: 'e01bed5363be41e9',
  'magic-formula': '7417794e6757c9d6',
  'mf-relaxation': '49c6b38cfed968d9',
  'aids-limited-slip': '1dbbc04d320fc580',
  'awd-locked-centre': 'e9eac947ca9d76fc',
  'random-steer-spins': 'd1f01b50b36c1f63',
};
