/**
 * The pinned digest of each determinism drive (src/sim/determinism-drives.ts), Box2D's
 * EXPECTED_HASH: every engine's test (node, QuickJS, Chromium, Firefox) compares with these.
 * Taken on Node 20 x64 at the commit that added them, and equal in every engine checked then.
 *
 * A change to the step that moves any number of the state by one ulp in any of these drives
 * changes its digest: re-pin only on purpose, say why in the commit, and keep the old digest in a
 * comment beside the new one, as tests/physics/baseline-hash.test.ts does.
 *
 * Re-pinned when the state gained its per-wheel surface factor (state.wheelGrip, four 1s in
 * every drive here): the drives hash every field of the state, so the new field moved every
 * digest, while no number the step computes changed (the channel digests of 169 drives over
 * every switch, and tests/physics/baseline-hash.test.ts, stayed as they were).
 */
export const EXPECTED_DIGESTS: Readonly<Record<string, string>> = {
  'corvette-blend': 'dda0fbe2085a4434', // was '38e16550f634b68b' before state.wheelGrip
  'dynamic-lecture': 'f17945172027d864', // was '3da4a649ae257c3f' before state.wheelGrip
  kinematic: '39a1d07198408990', // was 'e01bed5363be41e9' before state.wheelGrip
  'magic-formula': '106d69c15898008d', // was '7417794e6757c9d6' before state.wheelGrip
  'mf-relaxation': '9f59e65c9b83e9f0', // was '49c6b38cfed968d9' before state.wheelGrip
  'aids-limited-slip': 'f389d88d9441d6be', // was '1dbbc04d320fc580' before state.wheelGrip
  'awd-locked-centre': '1322c9d3e8a72265', // was 'e9eac947ca9d76fc' before state.wheelGrip
  'random-steer-spins': 'bbc84d90452c3d70', // was 'd1f01b50b36c1f63' before state.wheelGrip
};
