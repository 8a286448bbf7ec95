import { configWith } from '../src/sim/config/defaults';
import { getScene } from '../src/sim/scene/scene-registry';
import { Simulation } from '../src/sim/simulation';
import { RealisationSystem as NewSys } from '../src/sim/realisation/realisation-system';
import { RealisationSystem as OldSys } from './old-realisation/realisation-system';

const which = process.argv[2] ?? 'new';
const agents = Number(process.argv[3] ?? 10000);
const warm = Number(process.argv[4] ?? 300);
const steps = Number(process.argv[5] ?? 300);
const cfg = configWith({ seed: 7, scene: 'street', crowd: { subjects: agents } });
const sim = new Simulation(cfg, getScene('street'));
const sys = which === 'old' ? new OldSys(sim.ctx) : new NewSys(sim.ctx);
(sim as unknown as { realisation: unknown }).realisation = sys;
const gc = (globalThis as { gc?: () => void }).gc;
for (let i = 0; i < warm; i++) sim.step();
let wall: number[] = [];
let cpu = 0;
let garbage = 0, garbageN = 0;
// calibrate memoryUsage overhead
let cal = 0; { for (let i = 0; i < 50; i++) { const a = process.memoryUsage().heapUsed; const b = process.memoryUsage().heapUsed; if (b >= a) cal += b - a; } cal /= 50; }
const orig = sys.update.bind(sys);
const ctx = sim.ctx;
let stepsMeasured = 0;
sys.update = (c) => {
  const m0 = process.memoryUsage().heapUsed;
  const c0 = process.cpuUsage();
  const t0 = process.hrtime.bigint();
  orig(c);
  const t1 = process.hrtime.bigint();
  const c1 = process.cpuUsage(c0);
  const m1 = process.memoryUsage().heapUsed;
  wall.push(Number(t1 - t0) / 1e6);
  cpu += (c1.user + c1.system) / 1000;
  if (m1 >= m0) { garbage += m1 - m0 - cal; garbageN++; }
  stepsMeasured++;
};
const W0 = process.cpuUsage();
for (let i = 0; i < steps; i++) sim.step();
const W1 = process.cpuUsage(W0);
wall.sort((a, b) => a - b);
let people = 0; for (let i = 0; i < sim.world.count; i++) if ((sim.world.flags[i]! & 5) === 5) people++;
console.log(JSON.stringify({ which, agents, people, steps, realMedianMs: +wall[wall.length >> 1]!.toFixed(3), realMeanMs: +(wall.reduce((a, b) => a + b, 0) / wall.length).toFixed(3), realCpuMsPerStep: +(cpu / steps).toFixed(3), simCpuMsPerStep: +((W1.user + W1.system) / 1000 / steps).toFixed(3), garbageBytesPerStep: Math.round(garbage / Math.max(1, garbageN)), garbageSamples: garbageN }));
void ctx; void gc;
