// Two cars on one road, each stepping on its own: a stock Corvette cruising ahead, and a
// lighter, grippier one 25 m behind at full throttle. A puddle on the road's left half takes
// grip from whichever wheels are on it (setWheelGrip); when the chaser runs into the leader,
// an impulse along the line between them pushes both apart (applyImpulse).
// node two-cars.mjs → a line a second, and one for each hit.
import { createCar } from 'car-physics-engine';

const DT = 0.001;
const RADIUS_M = 2.2; // each car a circle, for the collision
const RESTITUTION = 0.3;
const lead = createCar({ initial: { speedMps: 15, gear: 2 } });
const chaser = createCar({
  params: { chassis: { massKg: 1200 }, tyres: { frictionCoefficient: 1.2 } },
  initial: { speedMps: 15, gear: 2, xM: -25, yM: 1.5 },
});
const cars = [
  { car: lead, controls: { throttle: 0.2, brake: 0, steer: 0, handbrake: 0 } },
  { car: chaser, controls: { throttle: 1, brake: 0, steer: 0, handbrake: 0 } },
];

// The surface under each wheel: the puddle is x 60…90 m, y > 0 (the road's left half).
function setSurface(car) {
  const { xM, yM, headingRad } = car.state;
  const [c, s] = [Math.cos(headingRad), Math.sin(headingRad)];
  const { wheelXM, wheelYM } = car.config;
  for (let k = 0; k < 4; k++) {
    const x = xM + c * wheelXM[k] - s * wheelYM[k];
    const y = yM + s * wheelXM[k] + c * wheelYM[k];
    car.setWheelGrip(k, x > 60 && x < 90 && y > 0 ? 0.3 : 1);
  }
}

// The world-frame velocity of a car's centre, m/s.
function velocity({ state: { vLongMps: u, vLatMps: v, headingRad: h } }) {
  return [u * Math.cos(h) - v * Math.sin(h), u * Math.sin(h) + v * Math.cos(h)];
}

// Two circles that touch and close: an impulse j along the line between the centres, at the
// point between them, +j on one car and −j on the other (momentum kept, some energy lost; the
// closing speed is the centres', the cars' yaw left out for brevity). Returns whether it pushed.
function collide(a, b, t) {
  const [dx, dy] = [b.state.xM - a.state.xM, b.state.yM - a.state.yM];
  const d = Math.hypot(dx, dy);
  const [nx, ny] = [dx / d, dy / d];
  const [va, vb] = [velocity(a), velocity(b)];
  const closing = (va[0] - vb[0]) * nx + (va[1] - vb[1]) * ny;
  if (d > 2 * RADIUS_M || closing <= 0) return false;
  const [ma, mb] = [a.params.chassis.massKg, b.params.chassis.massKg];
  const j = ((1 + RESTITUTION) * closing) / (1 / ma + 1 / mb);
  const [px, py] = [a.state.xM + nx * RADIUS_M, a.state.yM + ny * RADIUS_M];
  a.applyImpulse(-j * nx, -j * ny, px, py);
  b.applyImpulse(j * nx, j * ny, px, py);
  if (closing > 0.5)
    console.log(`${t.toFixed(3)} s  hit at ${closing.toFixed(2)} m/s, ${j.toFixed(0)} N·s`);
  return true;
}

const line = (name, { state: s }) =>
  `${name} x ${s.xM.toFixed(2)} y ${s.yM.toFixed(2)} ${(s.vLongMps * 3.6).toFixed(1)} km/h`;
for (let i = 1; i <= 8000; i++) {
  for (const { car, controls } of cars) {
    setSurface(car);
    car.step(DT, controls);
  }
  if (collide(lead, chaser, i * DT)) cars[1].controls.throttle = 0; // the chaser lifts off
  if (i % 1000 === 0)
    console.log(`${i / 1000} s  ${line('lead', lead)} · ${line('chaser', chaser)}`);
}
