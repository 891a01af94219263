/**
 * Guard for the lecture's chapters: with the lecture tyre and the "kinematic" or "dynamic"
 * lateral model, the channels that existed before the limit-physics work must stay
 * bit-identical. Each digest below was taken before any model beyond the lecture existed; a
 * change of any of these columns by one ulp changes the digest.
 *
 * Every digest is that of commit d6b45e4, the lecture's model as it landed: check that commit
 * out, run this file, and the same digests come out. (An earlier try re-pinned the four
 * "dynamic" ones after moving the front lateral forces' yaw moment to the axle centre; that
 * change tipped the default car into a spin at 0.9 g and was taken back: the lateral force acts
 * at its contact patch, track term included. Its one non-dissipative consequence, the track
 * moment's work, is what the energy tests allow: tests/physics/helpers.ts, trackMomentWorkJ.)
 *
 * Three digests were re-pinned on purpose by the sliding-tyre issue ("a sliding tyre pushes
 * against its slide": docs/model.md#a-sliding-tyre): the two "dynamic" drives on the Corvette and
 * the
 * hatchback's pass the tyres' peak (the handbrake slide at 5 s, the locked wheels of the
 * braking at 6 s, the spin of the limit-physics issue), where a tyre's force now turns towards
 * its sliding velocity; the lecture's own model of the peak and below is untouched, which the
 * kinematic and rolling-wheel digests here and the below-the-peak digests of
 * tests/physics/sliding.test.ts show. The d6b45e4 digests stand beside the new ones.
 *
 * Only the columns named in BASELINE_CHANNELS are hashed, so that new channels may be added.
 * The "blend" lateral model is not pinned: the limit-physics issue changes it on purpose.
 */
import { createHash } from 'node:crypto';
import { describe, expect, it } from 'vitest';
import { CHANNELS } from '../../packages/car-physics-engine/src/physics/channels';
import { runScenario } from '../../packages/car-physics-engine/src/sim/runner';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';

/** The channel list at d6b45e4, in its order. */
const BASELINE_CHANNELS = [
  't',
  'x',
  'y',
  'heading',
  'vLong',
  'vLat',
  'speed',
  'yawRate',
  'accelLong',
  'accelLat',
  'steerAngle',
  'throttle',
  'brake',
  'handbrake',
  'gear',
  'engineRpm',
  'loadFL',
  'loadFR',
  'loadRL',
  'loadRR',
  'loadFront',
  'loadRear',
  'slipRatioFL',
  'slipRatioFR',
  'slipRatioRL',
  'slipRatioRR',
  'slipAngleFront',
  'slipAngleRear',
  'wheelOmegaFL',
  'wheelOmegaFR',
  'wheelOmegaRL',
  'wheelOmegaRR',
  'forceLongFL',
  'forceLongFR',
  'forceLongRL',
  'forceLongRR',
  'forceLatFL',
  'forceLatFR',
  'forceLatRL',
  'forceLatRR',
  'gripFL',
  'gripFR',
  'gripRL',
  'gripRR',
  'driveForce',
  'dragForce',
  'rollingForce',
];

const drive = [
  { t: 0, throttle: 1 },
  { t: 3, steer: 0.4, throttle: 0.5 },
  { t: 5, steer: -0.6, handbrake: 1 },
  { t: 6, handbrake: 0, brake: 0.8, steer: 0 },
  { t: 8, brake: 0, throttle: 0.3, gear: 2 },
  { t: 9, throttle: 0, gear: -1, steer: 0.3 },
  { t: 10, throttle: 1 },
];

const BASELINE_CASES: { name: string; scenario: unknown; digest: string }[] = [
  {
    name: 'corvette, dynamic lateral, mixed drive with reverse',
    scenario: {
      preset: 'corvette',
      params: { model: { lateral: 'dynamic' } },
      initial: { speed: 5 },
      controls: drive,
      duration: 13,
    },
    // d6b45e4: b45cf75c761808c0ff7ee8e43edbe364932599279f128048281399eccf5d6117 (see above).
    digest: '34a9112f1c6aa10e69f7c67338b7c2b9a539ff1d8c246755a377f021d7ef35d4',
  },
  {
    name: 'corvette, kinematic lateral, mixed drive with reverse',
    scenario: {
      preset: 'corvette',
      params: { model: { lateral: 'kinematic' } },
      initial: { speed: 5 },
      controls: drive,
      duration: 13,
    },
    digest: '118f949a312922946e34e334e42421631025a3cc4f4cd15633590baabd32f12d',
  },
  {
    name: 'corvette, dynamic lateral, the spin of the limit-physics issue, dt 1/60',
    scenario: {
      preset: 'corvette',
      params: { model: { lateral: 'dynamic' } },
      dt: 1 / 60,
      initial: { speed: 22.5, gear: 3 },
      controls: [{ t: 0, throttle: 1, steer: 0.6 }],
      duration: 5,
    },
    // d6b45e4: 814bb061ae810d23c07542cfd70eddf4ebe77d466d76d5a6fc0c912100935e56 (see above).
    digest: '772bdc6b4ee2d1ecb678270cf4981509d5ee27e0f95b995a88d252267df4d028',
  },
  {
    name: 'corvette, dynamic, rolling wheels, no friction circle',
    scenario: {
      preset: 'corvette',
      params: { model: { lateral: 'dynamic', wheels: 'rolling', frictionCircle: false } },
      initial: { speed: 10 },
      controls: drive,
      duration: 12,
    },
    digest: '197dc83999f464fcf85913f7d8e4d6af8542d3d0acc45b0ff1eea32436b44019',
  },
  {
    name: 'lecture-basic (chapter 1)',
    scenario: { preset: 'lecture-basic', controls: drive, duration: 12 },
    digest: '86605427834a535b575ea67ab08d040cfd0d66d3f18d2450dfd466eeda4bb688',
  },
  {
    name: 'hatchback, dynamic lateral',
    scenario: {
      preset: 'hatchback',
      params: { model: { lateral: 'dynamic' } },
      controls: drive,
      duration: 12,
    },
    // d6b45e4: cb2ecf65d4e18815143dc591969ffc15db2fe763ef5614a036964fb434fd5334 (see above).
    digest: '48c4757a49e92e515b32540e4b8934eb6605a0714d49abd76bbcb17803846d71',
  },
];

/** SHA-256 of the baseline columns of every sample of a scenario, as hex. */
function baselineDigest(raw: unknown): string {
  const cols = BASELINE_CHANNELS.map((name) => CHANNELS.findIndex((c) => c.name === name));
  const row = new Float64Array(cols.length);
  const h = createHash('sha256');
  runScenario(parseScenario(raw), 1, (sample) => {
    for (let i = 0; i < cols.length; i++) row[i] = sample[cols[i]!]!;
    h.update(new Uint8Array(row.buffer));
  });
  return h.digest('hex');
}

describe('the lecture model is unchanged by the models beyond it', () => {
  it('still has every baseline channel', () => {
    for (const name of BASELINE_CHANNELS)
      expect(
        CHANNELS.some((c) => c.name === name),
        name,
      ).toBe(true);
  });
  for (const c of BASELINE_CASES) {
    it(`gives the baseline telemetry: ${c.name}`, () => {
      expect(baselineDigest(c.scenario)).toBe(c.digest);
    });
  }
});
