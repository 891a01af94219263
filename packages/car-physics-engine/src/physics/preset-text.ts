/**
 * Where each preset's numbers come from, in words: its description and its sources (the panel's
 * preset chooser, the CLI's `--list-presets`). Kept apart from the presets' patches
 * (./presets.ts) so that a program that only steps a car does not carry the text: the package
 * exports these from its `/schema` subpath (../engine/schema.ts).
 */

/** A preset's description and the sources of its numbers. */
export interface PresetNotes {
  /** What the preset is and what it turns on or changes, in a sentence or two. */
  readonly description: string;
  /** Where the numbers come from. */
  readonly source: string;
}

/** The notes of every preset, by its id (tests/package/text-split.test.ts: one per preset). */
export const PRESET_NOTES: { readonly [id: string]: PresetNotes } = {
  corvette: {
    description:
      'Every chapter of the model on: engine, gearbox, slip ratio, weight transfer, blended turning.',
    source:
      'Marco Monster, "Car Physics for Games" (2003): mass, ratios, differential, efficiency, wheel radius, C_drag, C_rr and the LS1 torque curve; wheelbase 2.65 m and body width 1.87 m (73.6 in) of the real car (Chevrolet’s published C5 coupé dimensions).',
  },
  'lecture-basic': {
    description:
      'Constant drive force × throttle, constant brake force, drag and rolling resistance, rolling wheels, kinematic turning, no weight transfer.',
    source: "The lecture's first chapter (eq. 1–6) with the Corvette's C_drag and C_rr.",
  },
  hatchback: {
    description:
      'A 940 kg front-driven hatch on narrow street tyres: little power, easy wheelspin in first, understeer at the limit.',
    source:
      'Published specs of the 1983 VW Golf GTI Mk1 (1.8 l): 860 kg kerb + 80 kg driver; wheelbase 2.40 m; front track 1.39 m; body width 1.61 m; about 61 % of the weight on the front wheels; 112 PS (82 kW) at 5800 rpm and 153 N·m at 3500 rpm, so the curve is drawn through 153 N·m at 3500 and 135 N·m at 5800 (82 kW) with an estimated shape elsewhere; close-ratio 020 gearbox (code 2H) 3.45 2.12 1.44 1.13 0.91, final drive 3.94; Cd 0.42 × A ≈ 1.8 m² → C_drag = ½·0.42·1.8·1.29 = 0.49; rolling resistance from a street tyre’s c_rr ≈ 0.012: c_rr·m·g = 110 N, matched by the linear model at 30 m/s → C_rr ≈ 3.7 (the lecture’s 12.8 is twice what this rule gives for the Corvette, as its author suspected); transverse transaxle without a bevel drive: efficiency 0.85 (estimate; manual transaxles are typically 0.85–0.9); 175/70 R13 tyres → rolling radius ≈ 0.28 m. Tyres: μ 0.9 for a 1980s street tyre on dry asphalt (a little under the lecture’s 1.0); a 70-series sidewall is softer than the Corvette’s, so C_a 16/19 per rad puts the lateral peak near 3° (front) and 2.7° (rear, stiffer: understeer); C_t 20 puts the traction peak near 4.5 % slip. Yaw inertia scaled from the lecture’s as m·L²: 2500 × (940/1500) × (2.40/2.65)² ≈ 1300 kg·m². Brake torque sized to lock the wheels on μ 0.9 with 20 % to spare (as the default does). Clutch capacity (with engine inertia only) 230 N·m, 1.5 × the peak torque (estimate, as the default’s 700 for the LS1).',
  },
  'rally-gravel': {
    description:
      'A 1480 kg four-wheel-drive turbo car on gravel, on the Magic Formula tyre: low grip, tyre forces that peak at large slip and fade slowly past it, slides that the throttle and handbrake steer.',
    source:
      'Specs of the 2004 Subaru Impreza WRX STi (the base of the Group N rally cars); the power and torque were checked against a review, the mass, wheelbase, gear and final-drive ratios are as commonly quoted but not checked against a primary source: 1480 kg kerb (3263 lb; a rally car strips the interior but adds a cage and a co-driver); wheelbase 2.525 m; track 1.49 m; body width 1.74 m (the GD STi’s wide arches, as commonly quoted); about 59 % of the weight on the front; 300 hp (224 kW) at 6000 rpm and 407 N·m (300 lb·ft) at 4000 rpm, so the curve goes through 407 at 4000 and 356 at 6000 (224 kW), with the turbo’s lack of boost below 2500 rpm estimated; six-speed 3.636 2.375 1.761 1.346 0.971 0.756, reverse 3.545, final drive 3.90; Cd ≈ 0.35 × A ≈ 2.1 m² → C_drag = ½·0.35·2.1·1.29 ≈ 0.47; 205/65 R15 gravel tyres → radius ≈ 0.32 m; CG raised to 0.55 m by the gravel ride height. Gravel: loose gravel is tabulated at μ ≈ 0.4–0.7 (the schema notes 0.5), so μ 0.55; on a loose surface the tyre ploughs and the force keeps rising to large slip, so the slopes are set from where the peak lies, slope = μ / peak slip: C_t 5.5 → peak near 10 % slip, C_a 4.6 front / 5.0 rear per rad → peak near 7° (front) and 6.3° (rear); rolling resistance on loose gravel c_rr ≈ 0.03 (about 2.5 × asphalt’s): c_rr·m·g = 435 N, matched by the linear model at 30 m/s → C_rr ≈ 14.5; all-wheel drive adds a centre differential and a rear bevel drive to the transaxle’s losses: efficiency 0.8 (estimate). Brakes sized to lock the wheels on μ 0.55 with margin; a hydraulic handbrake. Magic Formula tyre (model.tyre): no published gravel fit was found, so its curves are shaped, not fitted, to what is reported of loose surfaces (a late, round peak and a slow fade): longitudinal B 10, C 1.5, E 0.5 (peak at 23 % slip, 0.87 of it when locked); lateral B 9, C 1.3 (the typical side-force shape factor of Bakker, Nyborg and Pacejka, SAE 870421), E −0.5 (peak near 14°); load sensitivity 0.1 about F_z0 3600 N, the mean static wheel load. The lecture tyre’s C_t and C_a above stay for switching back to it. Clutch capacity (with engine inertia only) 610 N·m, 1.5 × the peak torque (estimate).',
  },
};

/** The notes of preset `id`; throws for an id that is not a preset. */
export function presetNotes(id: string): PresetNotes {
  const notes = Object.hasOwn(PRESET_NOTES, id) ? PRESET_NOTES[id] : undefined;
  if (notes === undefined) throw new Error(`no preset ${id}`);
  return notes;
}
