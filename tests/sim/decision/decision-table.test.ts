import { describe, expect, it } from 'vitest';
import { DecisionTable, WAITING_TYPE_NAMES, waitingTypeIndex } from '../../../src/sim/decision/decision-table';
import { configWith } from '../../../src/sim/config/defaults';
import { Zone } from '../../../src/sim/perception/social-perception';
import { Gender, Kind } from '../../../src/sim/world/entity-kind';

describe('decision tables read from the configuration', () => {
  it('waiting types are zone x {object, person}, named <zone>.object|person', () => {
    const t = new DecisionTable('waiting', configWith({}));
    expect(t.size).toBe(10);
    expect(WAITING_TYPE_NAMES[waitingTypeIndex(Zone.social, true)]).toBe('social.person');
    expect(t.names[t.typeOf(Zone.intimate, Kind.phone, Gender.none, Gender.female)]).toBe('intimate.object');
    expect(t.names[t.typeOf(Zone.extra, Kind.person, Gender.male, Gender.female)]).toBe('extra.person');
    expect(t.names[t.typeOf(Zone.public, Kind.bus, Gender.none, Gender.male)]).toBe('public.object');
  });
  it('waiting values are Table 1 (look = observed share, avg = observed mean)', () => {
    const t = new DecisionTable('waiting', configWith({}));
    const i = waitingTypeIndex(Zone.social, true);
    expect(t.look[i]).toBe(0.47);
    expect(t.avgS[i]).toBe(22.6);
    expect(t.look[waitingTypeIndex(Zone.intimate, true)]).toBe(0);
  });
  it('walking types are the five categories, gender relative to the subject', () => {
    const t = new DecisionTable('walking', configWith({}));
    expect(t.names).toEqual(['sameGender', 'oppositeGender', 'shops', 'cars', 'other']);
    expect(t.names[t.typeOf(Zone.social, Kind.person, Gender.female, Gender.female)]).toBe('sameGender');
    expect(t.names[t.typeOf(Zone.social, Kind.person, Gender.male, Gender.female)]).toBe('oppositeGender');
    expect(t.names[t.typeOf(Zone.extra, Kind.bus, Gender.none, Gender.female)]).toBe('cars');
    expect(t.names[t.typeOf(Zone.extra, Kind.picket, Gender.none, Gender.female)]).toBe('other');
    expect([t.minS[3], t.maxS[3], t.avgS[3]]).toEqual([0.1, 1.8, 0.93]); // Table 2, cars
  });
  it('a changed configuration value reaches the table (data, not code)', () => {
    const t = new DecisionTable('walking', configWith({ walking: { table: { shops: { choice: 0.5, look: 0.25 } } } }));
    expect(t.choice[2]).toBe(0.5);
    expect(t.look[2]).toBe(0.25);
  });
});
