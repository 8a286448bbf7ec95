import { Color, DoubleSide, ShaderMaterial, Vector2, Vector4 } from 'three';
import { Palette } from './palette';

/**
 * Shades the paper's three attention areas (our reading, docs in shared/MODEL.md) on a disc of the
 * shared unit sector geometry: per pixel, the point's distance and bearing in the body frame
 * decide social perception (intimate and personal all around; social and public outside the
 * blind cones behind the body; extra not sensed), and its bearing from the head facing decides
 * central and peripheral view. Area 1 = central and sensed, area 2 = peripheral only and sensed,
 * area 3 = perceived by one system only. Per instance: the body frame in `instanceMatrix`,
 * `aSector` = (0, outer radius m, pi, head yaw relative to the body rad).
 */
export function createAttentionAreaMaterial(opacity: number): ShaderMaterial {
  return new ShaderMaterial({
    uniforms: {
      uOpacity: { value: opacity },
      uZones: { value: new Vector4(0.45, 1.2, 3.6, 7.6) },
      uViewRange: { value: 25 },
      uBlindHalf: { value: new Vector2(Math.PI / 4, (75 * Math.PI) / 180) },
      uViewHalf: { value: new Vector2(Math.PI / 6, (100 * Math.PI) / 180) },
      uArea1: { value: new Color(Palette.area1) },
      uArea2: { value: new Color(Palette.area2) },
      uArea3: { value: new Color(Palette.area3) },
    },
    vertexShader: /* glsl */ `
      attribute vec4 aSector;
      varying vec2 vLocal;
      varying float vHeadRel;
      void main() {
        float ang = position.x * aSector.z;
        float r = mix(aSector.x, aSector.y, position.y);
        vLocal = vec2(cos(ang) * r, sin(ang) * r);
        vHeadRel = aSector.w;
        vec3 local = vec3(vLocal.x, 0.0, -vLocal.y);
        gl_Position = projectionMatrix * modelViewMatrix * instanceMatrix * vec4(local, 1.0);
      }
    `,
    fragmentShader: /* glsl */ `
      uniform float uOpacity;
      uniform vec4 uZones;
      uniform float uViewRange;
      uniform vec2 uBlindHalf;
      uniform vec2 uViewHalf;
      uniform vec3 uArea1;
      uniform vec3 uArea2;
      uniform vec3 uArea3;
      varying vec2 vLocal;
      varying float vHeadRel;
      const float PI = 3.141592653589793;
      void main() {
        float d = length(vLocal);
        float bearing = atan(vLocal.y, vLocal.x);
        float fromBack = PI - abs(bearing);
        bool sensed;
        if (d < uZones.y) sensed = true;
        else if (d < uZones.z) sensed = fromBack > uBlindHalf.x;
        else if (d < uZones.w) sensed = fromBack > uBlindHalf.y;
        else sensed = false;
        float h = bearing - vHeadRel;
        h = mod(h + PI, 2.0 * PI) - PI;
        float ah = abs(h);
        bool inRange = d <= uViewRange;
        bool central = inRange && ah <= uViewHalf.x;
        bool peripheral = inRange && ah <= uViewHalf.y;
        vec3 c;
        if (central && sensed) c = uArea1;
        else if (peripheral && sensed) c = uArea2;
        else if (peripheral != sensed) c = uArea3;
        else discard;
        gl_FragColor = vec4(c, uOpacity);
        #include <colorspace_fragment>
      }
    `,
    transparent: true,
    depthWrite: false,
    side: DoubleSide,
    toneMapped: false,
  });
}
