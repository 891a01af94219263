/**
 * Reading a recording file: a saved drive is taken with its setup as a setup file; refusals
 * name the field, the value and what is allowed (the scenario parser's, the page's setup
 * rules, a test rig, another step), and the announcement says what was loaded.
 */
import { describe, expect, it } from 'vitest';
import { loadedText, readRecording } from '../../src/ui/replay/replay-file';

const good = {
  preset: 'rally-gravel',
  params: { chassis: { massKg: 1300 }, tyres: { frictionCoefficient: 0.5 } },
  initial: { speed: 0, gear: 1, x: 4, y: -3.5, heading: 0 },
  dt: 0.001,
  duration: 12.34,
  controls: [{ t: 0, throttle: 1 }],
};
const read = (o: unknown, name = 'drive.json') =>
  readRecording(typeof o === 'string' ? o : JSON.stringify(o), name, 0.001);

describe('reading a recording file', () => {
  it('takes a saved drive, with its setup as the preset and the changes from it', () => {
    const r = read(good);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.recording.file).toEqual({ preset: 'rally-gravel', params: good.params });
    expect(r.recording.scenario.durationS).toBe(12.34);
    expect(loadedText(r.recording)).toBe(
      'Loaded drive.json: 12.3 s, preset rally-gravel, 2 parameters changed',
    );
  });

  it('refuses a bad file, naming what was wrong', () => {
    const cases: [unknown, string][] = [
      ['{ "preset": ', 'drive.json: not valid JSON ('],
      [[1, 2], 'drive.json: scenario: [1,2] is not allowed; expected a JSON object'],
      [
        { ...good, preset: 'tractor' },
        'drive.json: preset: "tractor" is not allowed; expected one of "corvette"',
      ],
      [
        { ...good, params: { chassis: { massKg: 5 } } },
        'drive.json: params.chassis.massKg: 5 is not allowed; expected a number from',
      ],
      [
        { ...good, duration: 3601 },
        'drive.json: duration: 3601 is not allowed; expected a number from 0 to 3600 s',
      ],
      [
        { ...good, controls: [{ t: 0, brake: -1 }] },
        'drive.json: controls[0].brake: -1 is not allowed; expected a number from 0 to 1',
      ],
      [
        { ...good, dt: 0.002 },
        "drive.json: dt: 0.002 is not allowed; expected 0.001 (the page's step, s)",
      ],
      [
        { ...good, test: { holdSpeed: true } },
        'drive.json: test.holdSpeed: true is not allowed; expected false',
      ],
      [{ ...good, speed: 3 }, 'drive.json: speed: unknown field; expected one of preset, params'],
    ];
    for (const [file, message] of cases) {
      const r = read(file);
      expect(r.ok, message).toBe(false);
      if (!r.ok) expect(r.message.startsWith(message), `${r.message} / ${message}`).toBe(true);
    }
  });
});
