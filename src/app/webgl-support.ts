/**
 * Whether this browser can give us a WebGL context (three.js needs WebGL 2). Probed on a
 * throw-away canvas so the real canvas is not bound to a context type.
 */
export function webglAvailable(): { ok: true } | { ok: false; reason: string } {
  try {
    if (typeof WebGL2RenderingContext === 'undefined') return { ok: false, reason: 'this browser has no WebGL 2 support' };
    const c = document.createElement('canvas');
    const gl = c.getContext('webgl2');
    if (!gl) return { ok: false, reason: 'WebGL 2 is disabled or unavailable (no context could be created)' };
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return { ok: true };
  } catch (err) {
    return { ok: false, reason: `WebGL failed to start: ${err instanceof Error ? err.message : String(err)}` };
  }
}
