/**
 * The quaternion core: pure functions over readonly records, no React and no three.js.
 * Convention: Hamilton (ij = k), w-first, mul(a, b) = ab. See DESIGN.md, Conventions.
 */
export * from './actions';
export * from './angles';
export * from './arcs';
export * from './basis';
export * from './codeSnippets';
export * from './codeSnippetsNative';
export * from './complex';
export * from './conjugation';
export * from './conventions';
export * from './derive';
export * from './doubleCover';
export * from './euler';
export * from './frameSteps';
export * from './frames';
export * from './inFrame';
export * from './interpolation';
export * from './matrices';
export * from './matrixCompare';
export * from './matrixRotation';
export * from './parseRotation';
export * from './planes';
export * from './planeTraces';
export * from './polar';
export * from './productTerms';
export * from './quat';
export * from './rotation';
export * from './rotationForms';
export * from './rotationInput';
export * from './rotationText';
export * from './slerp';
export * from './snippetSyntax';
export * from './sphere3';
export * from './tolerances';
export * from './traces';
export * from './unitBall';
export * from './vec3';
export * from './viewFraming';
export * from './workedExample';
