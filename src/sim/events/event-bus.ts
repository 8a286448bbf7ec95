import type { SimEvent } from './gaze-event';

export type SimEventListener = (e: SimEvent) => void;

/**
 * Synchronous observer list for simulation events. Listeners are called in subscription order;
 * they must only read the simulation (commands go through Simulation methods).
 */
export class EventBus {
  private listeners: SimEventListener[] = [];

  on(listener: SimEventListener): () => void {
    this.listeners.push(listener);
    return () => {
      const i = this.listeners.indexOf(listener);
      if (i >= 0) this.listeners.splice(i, 1);
    };
  }

  emit(e: SimEvent): void {
    for (let i = 0; i < this.listeners.length; i++) this.listeners[i]!(e);
  }

  /** Number of listeners; emitters skip building an event nobody would receive. */
  get size(): number {
    return this.listeners.length;
  }
}
