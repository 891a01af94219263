/**
 * The engine's words live apart from its numbers (packages/car-physics-engine/src/physics/
 * schema-text.ts, channel-text.ts, preset-text.ts), so each table must cover exactly what it
 * describes: every parameter of the schema, every channel in column order, every preset.
 */
import { describe, expect, it } from 'vitest';
import { CHANNELS } from '../../packages/car-physics-engine/src/physics/channels';
import {
  CHANNEL_DESCRIPTIONS,
  channelDescription,
  describedChannels,
} from '../../packages/car-physics-engine/src/physics/channel-text';
import { PRESETS } from '../../packages/car-physics-engine/src/physics/presets';
import {
  PRESET_NOTES,
  presetNotes,
} from '../../packages/car-physics-engine/src/physics/preset-text';
import {
  PARAM_GROUPS,
  SCHEMA,
  listParams,
} from '../../packages/car-physics-engine/src/physics/schema';
import {
  PARAM_DESCRIPTIONS,
  paramDescription,
} from '../../packages/car-physics-engine/src/physics/schema-text';

describe('the engine’s texts, kept apart from its numbers', () => {
  it('describes every parameter of the schema, and nothing else', () => {
    expect(Object.keys(PARAM_DESCRIPTIONS).sort()).toEqual([...PARAM_GROUPS].sort());
    for (const g of PARAM_GROUPS) {
      expect(Object.keys(PARAM_DESCRIPTIONS[g]).sort(), g).toEqual(Object.keys(SCHEMA[g]).sort());
    }
    for (const { group, key } of listParams()) {
      expect(paramDescription(group, key).length, `${group}.${key}`).toBeGreaterThan(10);
    }
    expect(() => paramDescription('chassis', 'massLb')).toThrow(/chassis\.massLb/);
    expect(() => paramDescription('chassis', 'toString')).toThrow(/chassis\.toString/);
  });

  it('describes every channel, in column order, and nothing else', () => {
    expect(Object.keys(CHANNEL_DESCRIPTIONS)).toEqual(CHANNELS.map((c) => c.name));
    const rows = describedChannels();
    expect(rows.map((c) => [c.name, c.unit])).toEqual(CHANNELS.map((c) => [c.name, c.unit]));
    for (const c of rows) expect(c.description.length, c.name).toBeGreaterThan(3);
    expect(channelDescription('loadRL')).toBe('vertical load, RL');
    expect(() => channelDescription('loadXX')).toThrow(/loadXX/);
  });

  it('gives every preset its description and sources, and no other', () => {
    expect(Object.keys(PRESET_NOTES).sort()).toEqual(PRESETS.map((p) => p.id).sort());
    for (const p of PRESETS) expect(presetNotes(p.id).source.length, p.id).toBeGreaterThan(40);
    expect(() => presetNotes('hovercraft')).toThrow(/hovercraft/);
  });
});
