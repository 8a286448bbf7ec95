import { DoubleSide, ShaderMaterial } from 'three';

/**
 * Flat, translucent sectors on the ground, one instance each. Per instance: `instanceMatrix`
 * (position and yaw of the frame the sector is drawn about), `instanceColor`, and `aSector`
 * = (inner radius m, outer radius m, half-angle rad, yaw offset rad). Position (u, v) of the
 * unit sector geometry becomes angle = offset + u * halfAngle, radius = mix(inner, outer, v);
 * the local point is (cos, 0, -sin) * radius (sim yaw convention, see coords.ts).
 */
export function createSectorMaterial(opacity: number): ShaderMaterial {
  return new ShaderMaterial({
    uniforms: { uOpacity: { value: opacity } },
    vertexShader: /* glsl */ `
      attribute vec4 aSector;
      varying vec3 vColor;
      void main() {
        float ang = aSector.w + position.x * aSector.z;
        float r = mix(aSector.x, aSector.y, position.y);
        vec3 local = vec3(cos(ang) * r, 0.0, -sin(ang) * r);
        #ifdef USE_INSTANCING_COLOR
          vColor = instanceColor;
        #else
          vColor = vec3(1.0);
        #endif
        gl_Position = projectionMatrix * modelViewMatrix * instanceMatrix * vec4(local, 1.0);
      }
    `,
    fragmentShader: /* glsl */ `
      uniform float uOpacity;
      varying vec3 vColor;
      void main() {
        gl_FragColor = vec4(vColor, uOpacity);
        #include <colorspace_fragment>
      }
    `,
    transparent: true,
    depthWrite: false,
    side: DoubleSide,
    toneMapped: false,
  });
}
