/**
 * The quaternion core: pure functions over readonly records, no React and no three.js.
 * Convention: Hamilton (ij = k), w-first, mul(a, b) = ab. See DESIGN.md, Conventions.
 */
export * from './angles';
export * from './arcs';
export * from './complex';
export * from './derive';
export * from './frames';
export * from './matrices';
export * from './planes';
export * from './polar';
export * from './quat';
export * from './rotation';
export * from './traces';
export * from './vec3';
