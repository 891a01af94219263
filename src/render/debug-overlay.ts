/**
 * The debug overlay: at each wheel its friction circle (radius μ·W_wheel: the most force the
 * tyre can give in any direction with the friction circle on) and the tyre force vector in
 * the wheel's frame (longitudinal along the wheel, lateral across it), both to one scale in
 * metres per newton; green while the tyre grips, red when its demand exceeds the circle. The
 * CG velocity shows as a cyan arrow. A text panel lists per-wheel load, slip and demand and
 * the frame statistics.
 */
import type { CarState } from 'car-physics-engine';
import { type CarConfig, WHEEL_COUNT, WHEEL_NAMES } from 'car-physics-engine/model';
import type { CarPose } from './car-view';

/** Frame figures for the debug panel. */
export interface DebugFrameInfo {
  fps: number;
  /** Main-thread time of the last frame (input, physics, drawing), ms. */
  workMs: number;
  /** 95th percentile of the recent frames' work, ms. */
  p95WorkMs: number;
  stepsLastFrame: number;
  alpha: number;
}

/**
 * Force drawing scale, m per N: a wheel's static friction circle is drawn with a radius of
 * 0.35 × the track width, so circles of neighbouring wheels do not overlap at rest.
 */
export function forceScaleMPerN(cfg: CarConfig): number {
  const p = cfg.params;
  const staticWheelN = cfg.weightN / 4;
  return (0.35 * p.chassis.trackWidthM) / (p.tyres.frictionCoefficient * staticWheelN);
}

function arrow(ctx: CanvasRenderingContext2D, x: number, y: number, dx: number, dy: number): void {
  const len = Math.hypot(dx, dy);
  ctx.moveTo(x, y);
  ctx.lineTo(x + dx, y + dy);
  if (len < 1e-6) return;
  const head = Math.min(0.25, len * 0.35);
  const ux = dx / len;
  const uy = dy / len;
  const ex = x + dx;
  const ey = y + dy;
  ctx.moveTo(ex, ey);
  ctx.lineTo(ex - head * (ux - 0.5 * uy), ey - head * (uy + 0.5 * ux));
  ctx.moveTo(ex, ey);
  ctx.lineTo(ex - head * (ux + 0.5 * uy), ey - head * (uy - 0.5 * ux));
}

/** Draws the overlay (stateless). */
export class DebugOverlay {
  /** World part: call with the world transform; `pxM` is one device pixel in metres. */
  drawWorld(
    ctx: CanvasRenderingContext2D,
    s: CarState,
    cfg: CarConfig,
    pose: CarPose,
    pxM: number,
  ): void {
    const mu = cfg.params.tyres.frictionCoefficient;
    const k = forceScaleMPerN(cfg);
    ctx.save();
    ctx.translate(pose.xM, pose.yM);
    ctx.rotate(pose.headingRad);
    ctx.lineCap = 'round';
    for (let w = 0; w < WHEEL_COUNT; w++) {
      ctx.save();
      ctx.translate(cfg.wheelXM[w]!, cfg.wheelYM[w]!);
      if (w < 2) ctx.rotate(pose.steerAngleRad);
      const sliding = s.gripDemand[w]! > 1;
      ctx.lineWidth = 1.5 * pxM;
      ctx.strokeStyle = sliding ? 'rgba(255,80,60,0.9)' : 'rgba(255,255,255,0.75)';
      ctx.beginPath();
      ctx.arc(0, 0, mu * s.wheelLoadN[w]! * k, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.lineWidth = 2.5 * pxM;
      ctx.strokeStyle = sliding ? '#ff503c' : '#4dff88';
      ctx.beginPath();
      arrow(ctx, 0, 0, s.tyreForceLongN[w]! * k, s.tyreForceLatN[w]! * k);
      ctx.stroke();
      ctx.restore();
    }
    // CG velocity, drawn as the distance covered in 0.25 s.
    ctx.lineWidth = 2 * pxM;
    ctx.strokeStyle = '#3fd8ff';
    ctx.beginPath();
    arrow(ctx, 0, 0, s.vLongMps * 0.25, s.vLatMps * 0.25);
    ctx.stroke();
    ctx.fillStyle = '#ffffff';
    ctx.beginPath();
    ctx.arc(0, 0, 3 * pxM, 0, 2 * Math.PI);
    ctx.fill();
    ctx.restore();
  }

  /**
   * Text panel, in CSS pixels at the top right, its top at `topCss` (below the switch chips).
   */
  drawPanel(
    ctx: CanvasRenderingContext2D,
    s: CarState,
    frame: Readonly<DebugFrameInfo>,
    wCss: number,
    topCss = 64,
  ): void {
    const lines = [
      `${frame.fps.toFixed(1)} fps · frame ${frame.workMs.toFixed(2)} ms · p95 ${frame.p95WorkMs.toFixed(2)} ms`,
      `${frame.stepsLastFrame} steps/frame · α ${frame.alpha.toFixed(2)} · t ${s.timeS.toFixed(2)} s`,
      `v ${s.vLongMps.toFixed(2)} / ${s.vLatMps.toFixed(2)} m/s · r ${s.yawRateRadps.toFixed(3)} rad/s`,
      `α front ${((s.slipAngleFrontRad * 180) / Math.PI).toFixed(1)}° · rear ${((s.slipAngleRearRad * 180) / Math.PI).toFixed(1)}°`,
      'wheel   load N   slip    demand',
    ];
    for (let w = 0; w < WHEEL_COUNT; w++) {
      lines.push(
        `${WHEEL_NAMES[w]}    ${s.wheelLoadN[w]!.toFixed(0).padStart(6)}  ${s.slipRatio[w]!.toFixed(3).padStart(6)}  ${s.gripDemand[w]!.toFixed(2).padStart(6)}`,
      );
    }
    lines.push('circle μ·W · arrow tyre force · cyan velocity');
    const lh = 15;
    const w = 340;
    const x = wCss - w - 12;
    const y = topCss;
    ctx.fillStyle = 'rgba(12,14,18,0.78)';
    ctx.fillRect(x, y, w, lines.length * lh + 10);
    ctx.font = '12px ui-monospace, "DejaVu Sans Mono", Menlo, monospace';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    ctx.fillStyle = '#e8f0ff';
    for (let i = 0; i < lines.length; i++) ctx.fillText(lines[i]!, x + 8, y + 6 + i * lh);
  }
}
