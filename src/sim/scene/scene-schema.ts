import { z } from 'zod';
import { ENTITY_KINDS } from '../world/entity-kind';

// The page forbids eval by its Content Security Policy; zod must not try to compile validators.
z.config({ jitless: true });

/**
 * Schema of a scene file (data/scenes/*.json): layout, lanes, routes, spawn rates, counts,
 * densities and subject placement. All lengths are metres, speeds metres per second, times
 * seconds, angles degrees (converted to radians when the crowd is built), rates per minute.
 *
 * Geometry convention: the street runs along +x; the road is the band `road.yMin..yMax`; every
 * sidewalk, crossing and region is an axis-aligned rectangle. Coordinates are those of one
 * "tile" of the scene; when a run needs more room than one tile has (crowd.scale, many
 * subjects) the crowd replicates the tile side by side (see src/sim/scene/scene-tiling.ts).
 * data/README.md gives the source of every number of the built-in scenes.
 */

const finite = z.number().finite();
const lengthM = z.number().gt(0).max(10000);
const nonNegM = z.number().min(0).max(10000);
const speedMps = z.number().min(0).max(60);
const share = z.number().min(0).max(1);
const idSchema = z.string().min(1).max(64).regex(/^[a-z0-9_-]+$/i, 'expected an id of letters, digits, - or _');

/** An axis-aligned rectangle on the ground, metres. */
export const rectSchema = z
  .object({ xMin: finite, xMax: finite, yMin: finite, yMax: finite })
  .strict()
  .superRefine((r, ctx) => {
    if (!(r.xMin < r.xMax)) ctx.addIssue({ code: 'custom', path: ['xMax'], message: `xMax ${r.xMax} m is not above xMin ${r.xMin} m; expected xMin < xMax` });
    if (!(r.yMin < r.yMax)) ctx.addIssue({ code: 'custom', path: ['yMax'], message: `yMax ${r.yMax} m is not above yMin ${r.yMin} m; expected yMin < yMax` });
  });
export type Rect = z.infer<typeof rectSchema>;

/** A ground point [x, y], metres. */
const pointSchema = z.tuple([finite, finite]);

/** A driving lane: a line y = const along the whole road; direction +1 drives toward +x, -1 toward -x. */
const laneSchema = z
  .object({
    id: idSchema,
    y: finite.describe('Centre line of the lane, metres'),
    direction: z.union([z.literal(1), z.literal(-1)]).describe('+1 drives toward +x, -1 toward -x'),
    halfWidthM: lengthM.describe('Half the lane width, metres (cars keep their centre within it)'),
  })
  .strict();

const sidewalkSchema = z
  .object({ id: idSchema, side: z.enum(['near', 'far']).describe('near: the subjects side; far: across the road'), area: rectSchema })
  .strict();

/** A pedestrian crossing: the road between xMin and xMax may be walked on. */
const crossingSchema = z.object({ id: idSchema, xMin: finite, xMax: finite }).strict().superRefine((c, ctx) => {
  if (!(c.xMin < c.xMax)) ctx.addIssue({ code: 'custom', path: ['xMax'], message: `xMax ${c.xMax} m is not above xMin ${c.xMin} m; expected xMin < xMax` });
});

/**
 * A static object (an entity others can look at). Box-shaped by default (`lengthM` along its facing
 * `yawDeg`, `widthM` across it); `round` objects use `lengthM` as diameter. `solid` objects block walking.
 */
const objectSchema = z
  .object({
    kind: z.enum(ENTITY_KINDS).refine((k) => k !== 'person', { message: 'expected an object kind; people come from flows, spots and subjects' }),
    x: finite,
    y: finite,
    yawDeg: z.number().min(-360).max(360).default(0),
    lengthM: lengthM,
    widthM: lengthM,
    heightM: lengthM,
    lookHM: nonNegM.optional().describe('Height others look at, metres (default half the height)'),
    round: z.boolean().default(false),
    solid: z.boolean().default(true),
    flags: z.array(z.enum(['farSide', 'unperceivable'])).default([]),
  })
  .strict();

/** A collision-only box (for example the panels of the shelter): blocks walking, is not an entity. */
const obstacleSchema = z
  .object({ x: finite, y: finite, yawDeg: z.number().min(-360).max(360).default(0), lengthM: lengthM, widthM: lengthM })
  .strict();

/** A walking route: a polyline people follow, each keeping a lateral offset within `widthM`. */
const routeSchema = z
  .object({
    id: idSchema,
    points: z.array(pointSchema).min(2).max(6).describe('Waypoints, metres (2 to 6)'),
    widthM: nonNegM.describe('Width of the band people spread over, metres'),
    crossAt: z.array(z.number().int().min(0)).default([]).describe('Waypoints at a kerb where the next segment crosses the road: people wait there until no car is near'),
  })
  .strict()
  .superRefine((r, ctx) => {
    r.crossAt.forEach((k, i) => {
      if (k >= r.points.length - 1) ctx.addIssue({ code: 'custom', path: ['crossAt', i], message: `waypoint ${k} has no next segment; expected an index below ${r.points.length - 1}` });
    });
  });

/** A normal distribution clipped to [minMps, maxMps]. */
const speedDistSchema = z
  .object({ meanMps: speedMps, sdMps: speedMps, minMps: speedMps, maxMps: speedMps })
  .strict()
  .superRefine((s, ctx) => {
    if (!(s.minMps <= s.meanMps && s.meanMps <= s.maxMps)) ctx.addIssue({ code: 'custom', path: ['meanMps'], message: `mean ${s.meanMps} m/s is outside [${s.minMps}, ${s.maxMps}]; expected minMps <= meanMps <= maxMps` });
  });

/** A stream of pedestrians along a route, kept at `count` people at a time (scale 1). */
const flowSchema = z
  .object({
    id: idSchema,
    route: idSchema,
    reverse: z.boolean().default(false).describe('walk the route from its last point to its first'),
    count: nonNegM.describe('People on the route at a time at crowd.scale 1'),
  })
  .strict();

const bodySchema = z
  .object({
    radiusM: lengthM.describe('Footprint radius of a person, metres'),
    heightFemaleM: lengthM,
    heightMaleM: lengthM,
    eyeBelowTopM: nonNegM.describe('Eyes below the top of the head, metres'),
    seatedHeightM: lengthM.describe('Top of the head when seated, metres'),
  })
  .strict();

const steeringSchema = z
  .object({
    relaxationS: z.number().gt(0).max(10).describe('Time to reach the desired velocity, seconds'),
    horizonS: z.number().gt(0).max(20).describe('Anticipation horizon for collisions with people, seconds'),
    senseRadiusM: lengthM.describe('Radius within which neighbours are considered, metres'),
    comfortMinM: nonNegM.describe('Extra clearance a person keeps beyond contact, lower bound, metres'),
    comfortMaxM: nonNegM.describe('Upper bound of that clearance, metres'),
    avoidGainMps: speedMps.describe('Strength of the anticipatory avoidance, m/s'),
    separationGainMps: speedMps.describe('Strength of the push away from people closer than contact plus comfort, m/s'),
    obstacleMarginM: nonNegM.describe('Clearance kept from objects and edges, metres'),
    obstacleGainMps: speedMps,
    waypointReachM: lengthM.describe('Distance at which a waypoint counts as reached, metres'),
    turnRateDegS: z.number().gt(0).max(3600).describe('Fastest turn of the body, degrees per second'),
    avoidanceRateHz: z
      .number()
      .gt(0)
      .max(1000)
      .describe('How often each walker recomputes its avoidance of people and objects, Hz (staggered across walkers; rounded to a whole number of simulation steps, at most once per step); the move and the hard constraints run every step'),
    maxSpeedFactor: z.number().min(1).max(3).describe('Top speed as a multiple of the preferred speed'),
  })
  .strict();

const carryShareSchema = z.object({ phone: share, bag: share }).strict();

/** A place where a waiting person stands or sits, facing `yawDeg`. */
const spotSchema = z
  .object({
    x: finite,
    y: finite,
    yawDeg: z.number().min(-360).max(360),
    posture: z.enum(['stand', 'sit']),
    carry: z.enum(['none', 'phone', 'bag']).default('none'),
  })
  .strict();

/** Areas filled on a grid with extra standing spots when more people wait than there are spots. */
const overflowSchema = z.object({ areas: z.array(rectSchema), spacingM: lengthM, yawDeg: z.number().min(-360).max(360) }).strict();

const subjectsSchema = z
  .object({
    route: idSchema.optional().describe('walking: the route subjects walk (its length is the studied stretch)'),
    speed: speedDistSchema.optional().describe('walking: preferred speed of subjects'),
    maxPerTile: z.number().int().min(1).max(100000).optional().describe('walking: subjects one tile holds at a time'),
    spots: z.array(spotSchema).optional().describe('waiting: where subjects wait, in order of use'),
    overflow: overflowSchema.optional(),
    carry: carryShareSchema.describe('Share of subjects (beyond the spots\' own carry) holding a phone / a bag'),
    waitS: z.object({ minS: nonNegM, maxS: nonNegM }).strict().optional().describe('waiting: how long a subject waits at least before boarding a bus of its line'),
    arrivalRoute: idSchema.optional().describe('waiting: route along which new waiting people come to their spot (from either end)'),
  })
  .strict();

const othersSchema = z
  .object({
    spots: z.array(spotSchema).describe('Non-subject waiting people at scale 1, one per spot'),
    waitS: z.object({ minS: nonNegM, maxS: nonNegM }).strict(),
  })
  .strict();

const idmSchema = z
  .object({
    accelMps2: z.number().gt(0).max(20),
    brakeMps2: z.number().gt(0).max(20),
    minGapM: nonNegM,
    headwayS: z.number().min(0).max(10),
  })
  .strict()
  .describe('Intelligent Driver Model parameters (Treiber et al. 2000)');

const carsSchema = z
  .object({
    lengthM: lengthM,
    widthM: lengthM,
    heightM: lengthM,
    speed: speedDistSchema,
    lanes: z.array(z.object({ lane: idSchema, ratePerMin: z.number().min(0).max(600) }).strict()).describe('car arrivals per minute per lane at scale 1'),
    arrivals: z
      .enum(['poisson', 'stratified'])
      .default('poisson')
      .describe('how arrivals fall in time at that rate: poisson (a Bernoulli draw per step) or stratified (one per mean gap, at a uniform point in it)'),
    idm: idmSchema,
  })
  .strict();

const busesSchema = z
  .object({
    lane: idSchema,
    stopX: finite.describe('x of the bus centre when stopped, metres'),
    firstAtS: nonNegM,
    intervalS: z.number().gt(0).max(36000),
    lines: z.number().int().min(1).max(100).describe('Bus lines serving the stop in turn; a waiting person waits for one of them'),
    dwellS: nonNegM.describe('Doors fully open, seconds'),
    doorS: z.number().gt(0).max(60).describe('Doors opening or closing, seconds'),
    doorOffsetsM: z.array(finite).min(1).describe('Door positions along the bus from its centre toward its front, metres'),
    lengthM: lengthM,
    widthM: lengthM,
    heightM: lengthM,
    speedMps: speedMps,
    alight: z.object({ min: z.number().int().min(0).max(100), max: z.number().int().min(0).max(100) }).strict().describe('People leaving each bus'),
    exitRoutes: z.array(idSchema).describe('Routes alighting people walk away along (from the door toward their first point)'),
  })
  .strict();

export const sceneSchema = z
  .object({
    name: z.string().min(1).max(64).regex(/^[a-z0-9_-]+$/, 'expected a scene name of lowercase letters, digits, - or _'),
    label: z.string().min(1),
    situation: z.enum(['waiting', 'walking']),
    defaultSubjects: z.number().int().min(0),
    description: z.string().optional(),
    /** y of the far sidewalk, metres: where the "other side of the street" fallback gaze points. */
    farSideY: finite,
    camera: z
      .object({ x: finite, y: finite, heightM: nonNegM, note: z.string().max(500).optional() })
      .strict()
      .optional()
      .describe('Where the observing camera stands (metres, ground position and lens height): annotation exports code torso facing relative to the line to it'),
    layout: z
      .object({
        ground: rectSchema,
        road: z.object({ yMin: finite, yMax: finite, lanes: z.array(laneSchema) }).strict(),
        sidewalks: z.array(sidewalkSchema).min(1),
        crossings: z.array(crossingSchema),
        farSide: rectSchema.describe('Region across the road: entities inside get Flag.farSide'),
        objects: z.array(objectSchema),
        obstacles: z.array(obstacleSchema),
      })
      .strict(),
    routes: z.array(routeSchema),
    pedestrians: z
      .object({
        body: bodySchema,
        femaleShare: share,
        speed: speedDistSchema,
        steering: steeringSchema,
        flows: z.array(flowSchema),
        maxPerTile: z.number().int().min(1).max(100000).describe('Non-subject people one tile holds before the crowd tiles the scene'),
      })
      .strict(),
    subjects: subjectsSchema,
    others: othersSchema.optional(),
    vehicles: z.object({ cars: carsSchema, buses: busesSchema.optional() }).strict(),
    tiling: z.object({ gapM: nonNegM.describe('Space between replicated tiles, metres') }).strict(),
  })
  .strict()
  .superRefine((s, ctx) => {
    const routeIds = new Set(s.routes.map((r) => r.id));
    const laneIds = new Set(s.layout.road.lanes.map((l) => l.id));
    const known = (set: Set<string>) => [...set].join(', ') || '(none)';
    if (!(s.layout.road.yMin < s.layout.road.yMax)) ctx.addIssue({ code: 'custom', path: ['layout', 'road', 'yMax'], message: `road yMax ${s.layout.road.yMax} m is not above yMin ${s.layout.road.yMin} m; expected yMin < yMax` });
    s.pedestrians.flows.forEach((f, i) => {
      if (!routeIds.has(f.route)) ctx.addIssue({ code: 'custom', path: ['pedestrians', 'flows', i, 'route'], message: `unknown route "${f.route}"; expected one of ${known(routeIds)}` });
    });
    s.vehicles.cars.lanes.forEach((l, i) => {
      if (!laneIds.has(l.lane)) ctx.addIssue({ code: 'custom', path: ['vehicles', 'cars', 'lanes', i, 'lane'], message: `unknown lane "${l.lane}"; expected one of ${known(laneIds)}` });
    });
    const bus = s.vehicles.buses;
    if (bus) {
      if (!laneIds.has(bus.lane)) ctx.addIssue({ code: 'custom', path: ['vehicles', 'buses', 'lane'], message: `unknown lane "${bus.lane}"; expected one of ${known(laneIds)}` });
      bus.exitRoutes.forEach((r, i) => {
        if (!routeIds.has(r)) ctx.addIssue({ code: 'custom', path: ['vehicles', 'buses', 'exitRoutes', i], message: `unknown route "${r}"; expected one of ${known(routeIds)}` });
      });
      if (bus.alight.min > bus.alight.max) ctx.addIssue({ code: 'custom', path: ['vehicles', 'buses', 'alight', 'min'], message: `min ${bus.alight.min} is above max ${bus.alight.max}; expected min <= max` });
    }
    const sub = s.subjects;
    if (s.situation === 'walking') {
      if (sub.route === undefined) ctx.addIssue({ code: 'custom', path: ['subjects', 'route'], message: 'missing; a walking scene needs the route its subjects walk' });
      else if (!routeIds.has(sub.route)) ctx.addIssue({ code: 'custom', path: ['subjects', 'route'], message: `unknown route "${sub.route}"; expected one of ${known(routeIds)}` });
      if (sub.speed === undefined) ctx.addIssue({ code: 'custom', path: ['subjects', 'speed'], message: 'missing; a walking scene needs the subjects\' speed distribution' });
      if (sub.maxPerTile === undefined) ctx.addIssue({ code: 'custom', path: ['subjects', 'maxPerTile'], message: 'missing; a walking scene needs how many subjects one tile holds' });
    } else {
      if (sub.spots === undefined || sub.spots.length === 0) ctx.addIssue({ code: 'custom', path: ['subjects', 'spots'], message: 'missing or empty; a waiting scene needs the spots where subjects wait' });
      if (sub.waitS === undefined) ctx.addIssue({ code: 'custom', path: ['subjects', 'waitS'], message: 'missing; a waiting scene needs how long subjects wait' });
      if (sub.arrivalRoute === undefined) ctx.addIssue({ code: 'custom', path: ['subjects', 'arrivalRoute'], message: 'missing; a waiting scene needs the route new waiting people arrive along' });
      else if (!routeIds.has(sub.arrivalRoute)) ctx.addIssue({ code: 'custom', path: ['subjects', 'arrivalRoute'], message: `unknown route "${sub.arrivalRoute}"; expected one of ${known(routeIds)}` });
    }
    for (const w of [sub.waitS, s.others?.waitS]) {
      if (w && w.minS > w.maxS) ctx.addIssue({ code: 'custom', path: w === sub.waitS ? ['subjects', 'waitS', 'minS'] : ['others', 'waitS', 'minS'], message: `minS ${w.minS} s is above maxS ${w.maxS} s; expected minS <= maxS` });
    }
    const st = s.pedestrians.steering;
    if (st.comfortMinM > st.comfortMaxM) ctx.addIssue({ code: 'custom', path: ['pedestrians', 'steering', 'comfortMinM'], message: `${st.comfortMinM} m is above comfortMaxM ${st.comfortMaxM} m; expected comfortMinM <= comfortMaxM` });
  });

/** A validated scene, as the crowd and the renderer read it. */
export type SceneDefinition = z.infer<typeof sceneSchema>;
export type SceneObject = SceneDefinition['layout']['objects'][number];
export type SceneRoute = SceneDefinition['routes'][number];
export type SceneSpot = z.infer<typeof spotSchema>;
export type SceneLane = SceneDefinition['layout']['road']['lanes'][number];
export type SpeedDistribution = z.infer<typeof speedDistSchema>;
