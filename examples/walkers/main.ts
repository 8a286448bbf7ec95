// A plain three.js page of its own, whose walking characters get idle gaze from the library.
import { Clock, Color, DirectionalLight, HemisphereLight, Mesh, MeshStandardMaterial, BoxGeometry, PerspectiveCamera, PlaneGeometry, Scene, Vector3, WebGLRenderer } from 'three';
import { IdleGaze, newGazePose } from 'idle-gaze-sandbox';
import { createProceduralHumanoid, groundOf, HumanoidGaze, rotationYOf } from 'idle-gaze-sandbox/three';

const canvas = document.getElementById('view') as HTMLCanvasElement;
const renderer = new WebGLRenderer({ canvas, antialias: true });
const scene = new Scene();
scene.background = new Color(0xdfe4ea);
const camera = new PerspectiveCamera(40, 1, 0.1, 100);
camera.position.set(4.5, 1.8, 6);
camera.lookAt(0, 1.2, -0.5);
scene.add(new HemisphereLight(0xffffff, 0x888877, 2), new DirectionalLight(0xffffff, 1.5));
const ground = new Mesh(new PlaneGeometry(40, 12), new MeshStandardMaterial({ color: 0xb9b4a8 }));
ground.rotation.x = -Math.PI / 2;
scene.add(ground);

// The library's world: the street's model (Table 2), the shop windows, then the walkers.
const gaze = new IdleGaze({ situation: 'walking', seed: 7 });
for (let i = 0; i < 5; i++) {
  const shop = new Mesh(new BoxGeometry(5, 3, 0.4), new MeshStandardMaterial({ color: [0x8aa1b1, 0xc9a66b, 0x9b7fa6][i % 3] }));
  shop.position.set(-12 + i * 6, 1.5, -3.2);
  scene.add(shop);
  gaze.addObject({ id: `shop${i}`, kind: 'shop', position: groundOf(shop.position), length: 5, width: 0.4, height: 3, lookHeight: 1.5 });
}
const speedScale = Number(new URLSearchParams(location.search).get('speed') ?? '1');
const walkers = [0, 1, 2, 3, 4, 5].map((i) => {
  const body = createProceduralHumanoid({ heightM: 1.62 + 0.05 * i, shirt: [0x4f7fa8, 0xa8574f, 0x5f9a5a, 0x8a6fb0, 0xc08a3e, 0x44505c][i] });
  scene.add(body);
  const w = { id: `walker${i}`, body, rig: new HumanoidGaze(body), dir: i % 2 ? -1 : 1, speed: (1.0 + 0.08 * i) * speedScale, phase: i };
  body.position.set(-5 + i * 2, 0, i % 2 ? 0.6 : -1.2);
  gaze.addPerson({ id: w.id, gender: i % 2 ? 'male' : 'female', position: groundOf(body.position), height: 1.62 + 0.05 * i });
  return w;
});

const clock = new Clock();
const pose = newGazePose();
function frame(): void {
  const dt = Math.min(0.1, clock.getDelta());
  for (const w of walkers) {
    // The host's own walking: back and forth along the sidewalk, legs swinging.
    if (Math.abs(w.body.position.x + w.dir * w.speed * dt) > 9) w.dir = -w.dir;
    w.body.position.x += w.dir * w.speed * dt;
    w.phase += dt * w.speed * 5;
    const facing = w.dir > 0 ? 0 : Math.PI;
    w.body.rotation.y = rotationYOf(facing);
    for (const [name, sign] of [['leftUpperLeg', 1], ['rightUpperLeg', -1]] as const) w.body.getObjectByName(name)!.rotation.x = w.speed > 0 ? sign * 0.35 * Math.sin(w.phase) : 0;
    gaze.update(w.id, { position: groundOf(w.body.position), velocity: { x: w.dir * w.speed, y: 0 }, facing });
  }
  gaze.advance(dt);
  for (const w of walkers) w.rig.apply(gaze.pose(w.id, pose));
  const { clientWidth: cw, clientHeight: ch } = canvas;
  if (canvas.width !== cw || canvas.height !== ch) { renderer.setSize(cw, ch, false); camera.aspect = cw / ch; camera.updateProjectionMatrix(); }
  renderer.render(scene, camera);
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);

// For the end-to-end test: where each neck joint (below the head) is drawn, canvas pixels, and the simulated time.
const v = new Vector3();
Object.assign(window, { walkersExample: { time: () => gaze.time, heads: () => walkers.map((w) => (w.body.getObjectByName('neck')!.getWorldPosition(v).project(camera), { x: ((v.x + 1) / 2) * canvas.width, y: ((1 - v.y) / 2) * canvas.height })) } });
