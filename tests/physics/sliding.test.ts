/**
 * A sliding tyre pushes against its slide (slide.ts, slide-demands.ts;
 * docs/model.md#a-sliding-tyre). The expectations are physical, not the code's numbers:
 *  - a contact patch in full slide rubs against the road, so its friction force points against
 *    the patch's sliding velocity (Pacejka's brush model in full sliding): a locked wheel's
 *    force opposes the wheel's velocity over the ground, a wheel spinning on ice pushes along
 *    its slip velocity, whatever the slip angle;
 *  - so a car whose four wheels are locked cannot be steered: the steering turns the wheels,
 *    and a force that points against the velocity whatever the wheel's heading gives no yaw
 *    moment on a straight slide (left and right loads equal);
 *  - with ABS the wheels stay near their peak, where nothing changed, so the car still turns;
 *  - below the peak nothing changed: drives that never pass it give the digests they gave
 *    before the change (taken on the commit before it), bit for bit.
 */
import { createHash } from 'node:crypto';
import { describe, expect, it } from 'vitest';
import { CHANNELS, CHANNEL_COUNT } from '../../packages/car-physics-engine/src/physics/channels';
import type { CarConfig } from '../../packages/car-physics-engine/src/physics/config';
import type { CarState } from '../../packages/car-physics-engine/src/physics/state';
import { step } from '../../packages/car-physics-engine/src/physics/step';
import { runScenario } from '../../packages/car-physics-engine/src/sim/runner';
import { parseScenario } from '../../packages/car-physics-engine/src/sim/scenario';
import { car, controls, start } from './helpers';

const TYRES = ['lecture', 'magicFormula'] as const;
const LATERAL = ['dynamic', 'blend'] as const;
const DT = 0.001;
const DEG = Math.PI / 180;

/** The angle between two plane vectors, rad (0…π). */
function angleBetween(ax: number, ay: number, bx: number, by: number): number {
  return Math.abs(Math.atan2(ax * by - ay * bx, ax * bx + ay * by));
}

/**
 * Wheel k's contact-patch sliding velocity in its own frame (along, across), m/s: the patch's
 * velocity over the ground minus the tread's, ω·r, along the wheel.
 */
function patchSlip(s: CarState, cfg: CarConfig, k: number): [number, number] {
  const cx = s.vLongMps - s.yawRateRadps * cfg.wheelYM[k]!;
  const cy = s.vLatMps + s.yawRateRadps * cfg.wheelXM[k]!;
  const d = k < 2 ? s.steerAngleRad : 0;
  const along = cx * Math.cos(d) + cy * Math.sin(d);
  const across = -cx * Math.sin(d) + cy * Math.cos(d);
  return [along - s.wheelOmegaRadps[k]! * cfg.params.wheels.radiusM, across];
}

/** Heading change over `steps` steps from `s` under constant controls, rad. */
function headingChange(
  s: CarState,
  cfg: CarConfig,
  c: ReturnType<typeof controls>,
  steps: number,
): { heading: number; yawRate: number } {
  const h0 = s.headingRad;
  let heading = 0;
  let yawRate = 0;
  for (let i = 0; i < steps; i++) {
    step(s, c, cfg, DT);
    heading = Math.max(heading, Math.abs(s.headingRad - h0));
    yawRate = Math.max(yawRate, Math.abs(s.yawRateRadps));
  }
  return { heading, yawRate };
}

describe('a sliding tyre', () => {
  for (const tyre of TYRES) {
    for (const lateral of LATERAL) {
      it(`${tyre}, ${lateral}: once all four wheels are locked, steering turns the car not at all`, () => {
        // Brakes strong enough to lock all four wheels (the default is sized to reach each
        // axle's grip limit near 1 g, which leaves the rear rolling).
        const cfg = car('corvette', { model: { tyre, lateral }, brakes: { maxTorqueNm: 20000 } });
        const s = start(cfg, { speedMps: 30, gear: 4 });
        let n = 0;
        while (!s.wheelOmegaRadps.every((w) => w === 0) && n < 2000) {
          step(s, controls({ brake: 1 }), cfg, DT);
          n++;
        }
        expect(s.wheelOmegaRadps.every((w) => w === 0)).toBe(true);
        expect(s.vLongMps).toBeGreaterThan(10);
        for (const steer of [0.3, -0.6, 1]) {
          const probe = structuredClone(s);
          const turned = headingChange(probe, cfg, controls({ brake: 1, steer }), 1500);
          expect(probe.wheelOmegaRadps.every((w) => w === 0)).toBe(true);
          expect(turned.heading).toBeLessThanOrEqual(1e-6);
          expect(turned.yawRate).toBeLessThanOrEqual(1e-6);
        }
      });
    }

    it(`${tyre}: braking and steering together, locked wheels hardly turn the car, ABS does`, () => {
      // The drive: from 30 m/s, full brake, steer 0.3 from 0.5 s, heading over 2 s.
      const turn = (abs: boolean) => {
        const cfg = car('corvette', {
          model: { tyre, lateral: 'dynamic' },
          brakes: { maxTorqueNm: 20000 },
          aids: { abs },
        });
        const s = start(cfg, { speedMps: 30, gear: 4 });
        for (let i = 0; i < 500; i++) step(s, controls({ brake: 1 }), cfg, DT);
        const h0 = s.headingRad;
        for (let i = 0; i < 2000; i++) step(s, controls({ brake: 1, steer: 0.3 }), cfg, DT);
        return Math.abs(s.headingRad - h0);
      };
      expect(turn(false)).toBeLessThanOrEqual(0.12);
      expect(turn(true)).toBeGreaterThanOrEqual(0.5);
    });

    it(`${tyre}: a locked wheel's force is within 1° of the opposite of its sliding velocity, −60°…60°`, () => {
      const cfg = car('corvette', {
        model: { tyre, lateral: 'dynamic' },
        brakes: { maxTorqueNm: 50000 },
      });
      for (let beta = -60; beta <= 60; beta += 5) {
        for (const steer of [0, 0.5]) {
          const s = start(cfg, { speedMps: 20, gear: 4 });
          s.vLongMps = 20 * Math.cos(beta * DEG);
          s.vLatMps = 20 * Math.sin(beta * DEG);
          s.wheelOmegaRadps.fill(0);
          // Two steps: the first turns the wheels to the steering, the second is judged.
          step(s, controls({ brake: 1, steer }), cfg, DT);
          step(s, controls({ brake: 1, steer }), cfg, DT);
          for (let k = 0; k < 4; k++) {
            expect(s.wheelOmegaRadps[k]).toBe(0);
            const [ux, uy] = patchSlip(s, cfg, k);
            const fx = s.tyreForceLongN[k]!;
            const fy = s.tyreForceLatN[k]!;
            const off = angleBetween(fx, fy, -ux, -uy);
            expect(off, `β ${beta}°, steer ${steer}, wheel ${k}`).toBeLessThanOrEqual(1 * DEG);
          }
        }
      }
    });

    it(`${tyre}: a wheel spinning on ice pushes within 1° of its slip velocity`, () => {
      const cfg = car('corvette', {
        model: { tyre, lateral: 'dynamic' },
        tyres: { frictionCoefficient: 0.1 },
      });
      for (let beta = -30; beta <= 30; beta += 10) {
        const s = start(cfg, { speedMps: 5, gear: 1 });
        s.vLongMps = 5 * Math.cos(beta * DEG);
        s.vLatMps = 5 * Math.sin(beta * DEG);
        // The driven rear wheels' tread at four times the ground speed: slip ratio ≈ 3.
        s.wheelOmegaRadps[2] = s.wheelOmegaRadps[3] = (4 * 5) / cfg.params.wheels.radiusM;
        step(s, controls({ throttle: 1 }), cfg, DT);
        step(s, controls({ throttle: 1 }), cfg, DT);
        for (const k of [2, 3]) {
          expect(s.slipRatio[k]).toBeGreaterThan(2);
          const [ux, uy] = patchSlip(s, cfg, k);
          const off = angleBetween(s.tyreForceLongN[k]!, s.tyreForceLatN[k]!, -ux, -uy);
          expect(off, `β ${beta}°, wheel ${k}`).toBeLessThanOrEqual(1 * DEG);
        }
      }
    });
  }
});

/**
 * Drives that stay below every tyre's peak (asserted: no wheel's combined demand passes 1 at any
 * step; they reach 0.47 on the lecture tyre, 0.19 on the Magic Formula), with the digests of all
 * their telemetry on the commit before the sliding direction (acfbcae): the blend starts at the
 * peak, so these must not move by one bit. (The blend lateral model is the dynamic one at these
 * speeds, hence the equal pairs.)
 */
const GENTLE = [
  { t: 0, throttle: 0.2 },
  { t: 3, steer: 0.03 },
  { t: 5, steer: 0 },
  { t: 6, steer: -0.025, throttle: 0.1 },
  { t: 9, steer: 0, throttle: 0, brake: 0.2 },
];
const gentle = (params: object) => ({
  preset: 'corvette',
  params,
  initial: { speed: 15, gear: 3 },
  controls: GENTLE,
  duration: 12,
});
const BELOW_PEAK: { name: string; scenario: unknown; digest: string }[] = [
  {
    name: 'lecture tyre, dynamic',
    scenario: gentle({ model: { tyre: 'lecture', lateral: 'dynamic' } }),
    digest: 'e3916911f94874f5e67d2e85b126440735d4239d83b886224f4e6902f4540636',
  },
  {
    name: 'lecture tyre, blend',
    scenario: gentle({ model: { tyre: 'lecture', lateral: 'blend' } }),
    digest: 'e3916911f94874f5e67d2e85b126440735d4239d83b886224f4e6902f4540636',
  },
  {
    name: 'Magic Formula tyre, dynamic',
    scenario: gentle({ model: { tyre: 'magicFormula', lateral: 'dynamic' } }),
    digest: '479edd053493e5a53cf72322af05a3ce233e3ee77b7ffc18326dad54ff8bccbf',
  },
  {
    name: 'Magic Formula tyre, blend',
    scenario: gentle({ model: { tyre: 'magicFormula', lateral: 'blend' } }),
    digest: '479edd053493e5a53cf72322af05a3ce233e3ee77b7ffc18326dad54ff8bccbf',
  },
  {
    name: 'Magic Formula tyre with a relaxation length of 0.3 m, dynamic',
    scenario: gentle({
      model: { tyre: 'magicFormula', lateral: 'dynamic' },
      tyres: { relaxationLengthM: 0.3 },
    }),
    digest: '430ec14a7ebdbb5068d434d31d733f49bec6cb297bb4f767059b36d18948267c',
  },
];

/** The digest of every channel of every sample, and the largest combined demand seen. */
function digestOf(raw: unknown): { digest: string; maxDemand: number } {
  const grip = ['gripFL', 'gripFR', 'gripRL', 'gripRR'].map((n) =>
    CHANNELS.findIndex((c) => c.name === n),
  );
  const row = new Float64Array(CHANNEL_COUNT);
  const h = createHash('sha256');
  let maxDemand = 0;
  runScenario(parseScenario(raw), 1, (sample) => {
    for (let i = 0; i < CHANNEL_COUNT; i++) row[i] = sample[i]!;
    for (const g of grip) maxDemand = Math.max(maxDemand, sample[g]!);
    h.update(new Uint8Array(row.buffer));
  });
  return { digest: h.digest('hex'), maxDemand };
}

describe('below the peak nothing changed', () => {
  for (const c of BELOW_PEAK) {
    it(`gives the telemetry it gave before: ${c.name}`, () => {
      const { digest, maxDemand } = digestOf(c.scenario);
      expect(maxDemand).toBeLessThanOrEqual(1);
      expect(digest).toBe(c.digest);
    });
  }
});
