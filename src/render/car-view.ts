/**
 * The car from above, to scale from its parameters: the wheels sit at the body-frame wheel
 * positions of the config (b ahead of and c behind the centre of gravity, half the track to
 * each side), each 2·r long; the front ones turn by the steering angle δ. The body covers the
 * wheelbase plus overhangs proportional to the wheel radius, and is `chassis.widthM` wide (the
 * body width the lab's lane-change gates are sized for). Brake lights show the brake and
 * handbrake, reversing lights the reverse gear, and tread lines on the tyres turn with the
 * wheel's spin (so wheelspin and lock-up are visible).
 */
import type { CarState } from 'car-physics-engine';
import { type CarConfig, WHEEL_COUNT } from 'car-physics-engine/model';

/** Where and how the car is drawn (interpolated between two steps). */
export interface CarPose {
  /** Centre of gravity, m. */
  xM: number;
  yM: number;
  /** Heading, rad, counter-clockwise from east. */
  headingRad: number;
  /** Front wheel angle δ, rad. */
  steerAngleRad: number;
}

/** Derived drawing dimensions, m. */
export interface CarDims {
  tyreWidthM: number;
  frontOverhangM: number;
  rearOverhangM: number;
  bodyWidthM: number;
}

let lastCfg: CarConfig | null = null;
let lastDims: CarDims | null = null;

/**
 * The drawing dimensions for a config: the body width is `chassis.widthM`; the overhangs and
 * the tyres' width are not model parameters and are derived from the wheel radius.
 */
export function carDims(cfg: CarConfig): CarDims {
  // One config per parameter change: keep the last answer (no allocation per frame).
  if (cfg === lastCfg && lastDims) return lastDims;
  lastCfg = cfg;
  lastDims = computeDims(cfg);
  return lastDims;
}

function computeDims(cfg: CarConfig): CarDims {
  const r = cfg.params.wheels.radiusM;
  const tyre = Math.min(0.4, Math.max(0.12, 0.75 * r));
  return {
    tyreWidthM: tyre,
    frontOverhangM: 3 * r,
    rearOverhangM: 2.7 * r,
    bodyWidthM: cfg.params.chassis.widthM,
  };
}

/** Number of tread lines across a tyre's visible length. */
const TREADS = 4;

function roundRect(
  ctx: CanvasRenderingContext2D,
  x: number,
  y: number,
  w: number,
  h: number,
  r: number,
): void {
  ctx.moveTo(x + r, y);
  ctx.lineTo(x + w - r, y);
  ctx.arcTo(x + w, y, x + w, y + r, r);
  ctx.lineTo(x + w, y + h - r);
  ctx.arcTo(x + w, y + h, x + w - r, y + h, r);
  ctx.lineTo(x + r, y + h);
  ctx.arcTo(x, y + h, x, y + h - r, r);
  ctx.lineTo(x, y + r);
  ctx.arcTo(x, y, x + r, y, r);
  ctx.closePath();
}

/** Draws one car; keeps the wheels' rotation angles between frames. */
export class CarView {
  /** Rotation angle of each wheel, rad (for the tread lines), kept in [0, 2π). */
  private readonly phaseRad = new Float64Array(WHEEL_COUNT);
  bodyColor = '#d6322e';

  /** Turns the wheels by their spin over `dtS` seconds. */
  advanceWheels(s: CarState, dtS: number): void {
    const tau = 2 * Math.PI;
    for (let k = 0; k < WHEEL_COUNT; k++) {
      let p = this.phaseRad[k]! + s.wheelOmegaRadps[k]! * dtS;
      p %= tau;
      if (p < 0) p += tau;
      this.phaseRad[k] = p;
    }
  }

  /**
   * Draws the car at `pose`. The context carries the world transform (metres, y north) and is
   * left as it was.
   */
  draw(ctx: CanvasRenderingContext2D, s: CarState, cfg: CarConfig, pose: CarPose): void {
    const p = cfg.params;
    const b = p.chassis.cgToFrontAxleM;
    const c = p.chassis.cgToRearAxleM;
    const r = p.wheels.radiusM;
    const dims = carDims(cfg);
    const front = b + dims.frontOverhangM;
    const rear = -(c + dims.rearOverhangM);
    const len = front - rear;
    const hw = dims.bodyWidthM / 2;

    ctx.save();
    ctx.translate(pose.xM, pose.yM);
    ctx.rotate(pose.headingRad);

    // Shadow.
    ctx.fillStyle = 'rgba(0,0,0,0.28)';
    ctx.beginPath();
    roundRect(ctx, rear + 0.12, -hw - 0.12, len, 2 * hw, 0.45);
    ctx.fill();

    // Body, with the cabin and windows.
    ctx.fillStyle = this.bodyColor;
    ctx.beginPath();
    roundRect(ctx, rear, -hw, len, 2 * hw, 0.4);
    ctx.fill();
    ctx.fillStyle = 'rgba(0,0,0,0.18)';
    ctx.fillRect(rear + 0.05, -0.06, len - 0.1, 0.12);
    const wsFront = b * 0.55;
    const wsBack = wsFront - 0.6;
    ctx.fillStyle = '#1d2a3a';
    ctx.beginPath();
    ctx.moveTo(wsFront, hw - 0.18);
    ctx.lineTo(wsFront, -hw + 0.18);
    ctx.lineTo(wsBack, -hw + 0.28);
    ctx.lineTo(wsBack, hw - 0.28);
    ctx.closePath();
    ctx.fill();
    const roofBack = wsBack - 1.0;
    ctx.fillStyle = '#b72a27';
    ctx.fillRect(roofBack, -hw + 0.28, wsBack - roofBack, 2 * hw - 0.56);
    ctx.fillStyle = '#1d2a3a';
    ctx.fillRect(roofBack - 0.45, -hw + 0.32, 0.45, 2 * hw - 0.64);

    // Lights: head (front corners), brake and reverse (rear corners).
    ctx.fillStyle = '#fff4c2';
    ctx.fillRect(front - 0.12, hw - 0.42, 0.1, 0.3);
    ctx.fillRect(front - 0.12, -hw + 0.12, 0.1, 0.3);
    const braking = s.brake > 0.05 || s.handbrake > 0.05;
    if (braking) {
      ctx.fillStyle = 'rgba(255,40,30,0.35)';
      ctx.beginPath();
      ctx.arc(rear - 0.1, hw - 0.3, 0.55, 0, 2 * Math.PI);
      ctx.arc(rear - 0.1, -hw + 0.3, 0.55, 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.fillStyle = braking ? '#ff3b2f' : '#6e1512';
    ctx.fillRect(rear + 0.02, hw - 0.45, 0.1, 0.33);
    ctx.fillRect(rear + 0.02, -hw + 0.12, 0.1, 0.33);
    if (s.gear < 0) {
      ctx.fillStyle = '#f4f4f4';
      ctx.fillRect(rear + 0.02, hw - 0.62, 0.1, 0.14);
      ctx.fillRect(rear + 0.02, -hw + 0.48, 0.1, 0.14);
    }

    // Wheels, on top of the body so that the steering shows.
    const tw = dims.tyreWidthM;
    for (let k = 0; k < WHEEL_COUNT; k++) {
      ctx.save();
      ctx.translate(cfg.wheelXM[k]!, cfg.wheelYM[k]!);
      if (k < 2) ctx.rotate(pose.steerAngleRad);
      ctx.fillStyle = '#141414';
      ctx.fillRect(-r, -tw / 2, 2 * r, tw);
      // Tread lines: the surface moves by ω·r, so a line at arc position φ·r + i·(πr/TREADS)
      // shows where it is on the visible (upper) half of the tyre.
      ctx.fillStyle = '#4a4a4a';
      const phase = this.phaseRad[k]!;
      for (let i = 0; i < TREADS; i++) {
        const ang = (phase + (i * Math.PI) / TREADS) % Math.PI;
        const x = -r * Math.cos(ang);
        ctx.fillRect(x - 0.015, -tw / 2, 0.03, tw);
      }
      ctx.restore();
    }
    ctx.restore();
  }
}
