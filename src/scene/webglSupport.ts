/**
 * Whether this browser can start WebGL 2 (which three.js needs). Asked before three.js is
 * loaded or a renderer is made: without WebGL the page shows its flat picture at once, and
 * three.js never logs its "Error creating WebGL context". Plain DOM, so the page's first bundle
 * can ask it without loading three.js.
 */
let answer: boolean | undefined;

/**
 * True when a WebGL 2 context can be made. Asked once per page; the probe's context is released
 * at once, so the page still has one live context, the canvas's.
 */
export function webglAvailable(): boolean {
  if (answer === undefined) {
    const context = document.createElement('canvas').getContext('webgl2');
    answer = context !== null;
    context?.getExtension('WEBGL_lose_context')?.loseContext();
  }
  return answer;
}
