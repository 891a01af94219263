// A car of car-physics-engine on a canvas, seen from above and driven with the keyboard.
// The physics steps at a fixed 1 ms whatever the frame rate (FixedStepLoop); each frame draws
// the car between the last two steps (lerpPose with the loop's alpha), so it moves smoothly.
import {
  FixedStepLoop,
  NO_GEAR_REQUEST,
  createCar,
  createPose,
  lerpPose,
  poseOf,
} from 'car-physics-engine';

const canvas = document.getElementById('view');
const ctx = canvas.getContext('2d');
const hud = document.getElementById('hud');
const help = hud.textContent.trim();
const PX_PER_M = 16; // the view's scale

const car = createCar({ preset: 'corvette' });
const loop = new FixedStepLoop({ dtS: 0.001 });
const controls = { throttle: 0, brake: 0, steer: 0, handbrake: 0, gearRequest: NO_GEAR_REQUEST };
const before = createPose(); // the car's pose before the last step
const drawn = createPose(); // where it is drawn this frame

// The keys held down.
const held = new Set();
addEventListener('keydown', (e) => {
  held.add(e.code);
  if (e.code.startsWith('Arrow') || e.code === 'Space') e.preventDefault();
});
addEventListener('keyup', (e) => held.delete(e.code));
addEventListener('blur', () => held.clear());
document.addEventListener('visibilitychange', () => loop.resync()); // no jump after a hidden tab
const key = (a, b) => (held.has(a) || held.has(b) ? 1 : 0); // 1 while either is held

// Keys to pedals, once a frame. At a standstill, ↓ selects reverse and ↑ first gear; in
// reverse ↓ is the throttle and ↑ the brake. The automatic does the rest.
function readKeys() {
  const up = key('ArrowUp', 'KeyW');
  const down = key('ArrowDown', 'KeyS');
  const gear = car.state.gear;
  const stopped = Math.abs(car.state.vLongMps) < 0.5;
  if (stopped && down && !up && gear >= 0) controls.gearRequest = -1;
  else if (stopped && up && !down && gear < 1) controls.gearRequest = 1;
  const reverse = gear === -1;
  controls.throttle = reverse ? down : up;
  controls.brake = reverse ? up : down;
  controls.handbrake = held.has('Space') ? 1 : 0;
}

// One fixed step. The steering follows the keys at 3 /s (a keyboard has no half lock).
function step(dtS) {
  const target = key('ArrowLeft', 'KeyA') - key('ArrowRight', 'KeyD');
  const most = 3 * dtS;
  controls.steer += Math.max(-most, Math.min(most, target - controls.steer));
  poseOf(car.state, before);
  car.step(dtS, controls);
  controls.gearRequest = NO_GEAR_REQUEST; // a request is for one step
}

function draw(pose) {
  const dpr = devicePixelRatio;
  const w = Math.round(canvas.clientWidth * dpr);
  const h = Math.round(canvas.clientHeight * dpr);
  if (canvas.width !== w || canvas.height !== h) [canvas.width, canvas.height] = [w, h];
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = '#2b3a2b';
  ctx.fillRect(0, 0, w, h);
  // The camera follows the car: world metres, y up (the engine's heading is counter-clockwise).
  const s = PX_PER_M * dpr;
  ctx.setTransform(s, 0, 0, -s, w / 2 - s * pose.xM, h / 2 + s * pose.yM);
  ctx.strokeStyle = '#4a5e4a';
  ctx.lineWidth = 1 / s;
  const [x0, x1] = [pose.xM - w / s, pose.xM + w / s];
  const [y0, y1] = [pose.yM - h / s, pose.yM + h / s];
  ctx.beginPath();
  for (let x = Math.floor(x0 / 10) * 10; x < x1; x += 10) {
    ctx.moveTo(x, y0);
    ctx.lineTo(x, y1);
  }
  for (let y = Math.floor(y0 / 10) * 10; y < y1; y += 10) {
    ctx.moveTo(x0, y);
    ctx.lineTo(x1, y);
  }
  ctx.stroke();
  // The car: four wheels (the front ones steered) under a body around the axles.
  const { wheelXM, wheelYM } = car.config;
  const [front, rear, half] = [wheelXM[0], wheelXM[2], wheelYM[0]];
  const r = car.params.wheels.radiusM;
  ctx.translate(pose.xM, pose.yM);
  ctx.rotate(pose.headingRad);
  ctx.fillStyle = '#111';
  for (let k = 0; k < 4; k++) {
    ctx.save();
    ctx.translate(wheelXM[k], wheelYM[k]);
    if (k < 2) ctx.rotate(pose.steerAngleRad);
    ctx.fillRect(-r, -0.13, 2 * r, 0.26);
    ctx.restore();
  }
  ctx.fillStyle = '#c22';
  ctx.fillRect(rear - 0.8, 0.12 - half, front - rear + 1.7, 2 * half - 0.24);
}

function frame(nowMs) {
  readKeys();
  loop.frame(nowMs, step);
  draw(lerpPose(before, car.state, loop.alpha, drawn));
  const st = car.state;
  const gear = st.gear === -1 ? 'R' : st.gear === 0 ? 'N' : st.gear;
  hud.textContent = `${(st.vLongMps * 3.6).toFixed(0)} km/h · gear ${gear} · ${st.engineRpm.toFixed(0)} rpm\n${help}`;
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
