// The whole engine package for size-limit (.size-limit.json): every export of its three built
// entries in one bundle, so that the code they share is counted once.
export * from '../packages/car-physics-engine/dist/index.js';
export * as schema from '../packages/car-physics-engine/dist/schema.js';
export * as model from '../packages/car-physics-engine/dist/model.js';
