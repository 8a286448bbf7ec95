import { z } from 'zod';

/**
 * Schema of a scene file (data/scenes/*.json): layout, lanes, spawn rates, counts, densities.
 * PLACEHOLDER: the scenes issue (#3) owns this file and extends the layout part.
 */
export const sceneSchema = z
  .object({
    name: z.string().min(1),
    label: z.string().min(1),
    situation: z.enum(['waiting', 'walking']),
    defaultSubjects: z.number().int().min(0),
  })
  .passthrough();

export type SceneDefinition = z.infer<typeof sceneSchema>;
