/**
 * The page's entry point: finds the elements, builds the setup store and its persistence,
 * the App, the touch controls, the telemetry and the parameter panel, connects them and
 * starts. Wiring only.
 *
 * Subscribers of the setup store, in order: the App (it recompiles the car, and says when it
 * had to adapt it), the telemetry, the persistence, the panel (it shows what the others said).
 */
import { App } from './app';
import { TouchInput } from './input/touch';
import { type PageHook, createPageHook } from './page-hook';
import './style.css';
import { LiveTelemetry } from './telemetry/live';
import { LivePanel } from './ui/live-panel';
import { mountInspector } from './ui/inspector/inspector';
import { mountLessons } from './ui/lessons/lessons';
import { mountReplayBar } from './ui/replay/replay-bar';
import { mountLapPanel } from './ui/laps/lap-panel';
import { LapSession, createLapsHook } from './ui/laps/lap-session';
import { SetupPersistence, persistSetup } from './setup/setup-persistence';
import { SetupStore } from './setup/setup-store';
import { ShadowCars, choiceOfToken } from './ui/shadows/shadow-cars';
import { mountShadowPanel } from './ui/shadows/shadow-panel';

declare global {
  interface Window {
    /** Read-only view of the sandbox for end-to-end tests and the console. */
    __sandbox?: PageHook;
    /** The test-track lab's dialog, once loaded (for end-to-end tests). */
    __lab?: import('./ui/lab/lab-panel').LabPanel;
  }
}

function byId<T extends HTMLElement>(id: string, type: new () => T): T {
  const el = document.getElementById(id);
  if (!(el instanceof type)) throw new Error(`index.html lacks #${id}`);
  return el;
}

function safeStorage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

performance.mark('sandbox:script');
const canvas = byId('view-canvas', HTMLCanvasElement);
const storage = safeStorage();
const persistence = new SetupPersistence({ location, history, storage, window });
const start = persistence.initial();
const setup = new SetupStore(start);
// The App's actions run the touch buttons' Help; it exists before the buttons are pressed.
let app: App | null = null;
const touch = new TouchInput(byId('touch', HTMLElement), window, (a) => {
  if (a === 'help') app?.help.toggle();
});
app = new App(
  { canvas, help: byId('help', HTMLElement) },
  {
    window,
    storage,
    getGamepads: 'getGamepads' in navigator ? () => navigator.getGamepads() : null,
    createAudioContext: () => new AudioContext(),
    touch,
  },
  { setup },
);
performance.mark('sandbox:constructed');
const telemetry = new LiveTelemetry(app, setup, {
  dtS: app.loop.options.dtS,
  // About one chart per frame: an update of all six spreads over four to six frames (10 to
  // 15 updates a second), and no frame spends much more than a millisecond on the charts.
  charts: { frameBudgetMs: 0.5 },
});
persistSetup(setup, persistence);
const panel = new LivePanel(app, setup, { notes: start.notes });
// Laps, sectors and the best-lap ghost: their details in the Compare section.
const laps = new LapSession(app, { storage });
const lapPanel = mountLapPanel(byId('compare', HTMLElement), laps);
// Shadow cars: the driver's inputs on other setups, in the Compare section; the link's first.
const shadows = new ShadowCars(app, setup);
const shadowPanel = mountShadowPanel(byId('compare', HTMLElement), shadows, setup);
// The shadow cars on the track map too (their view layer's cars: position and colour).
lapPanel.map.addCars(() => shadows.layer.cars);
const addLinkShadows = (tokens: readonly string[], notes: readonly string[]): void => {
  const said = [...notes];
  for (const t of tokens) {
    const why = shadows.add(choiceOfToken(t));
    if (why) said.push(why);
  }
  if (said.length > 0) shadowPanel.say(said.join(' '));
};
addLinkShadows(start.shadows, []);
shadows.onChange(() => persistence.setShadows(shadows.tokens()));
persistence.onShadowLinkChange((tokens, notes) => {
  for (let k = shadows.shadows.length - 1; k >= 0; k--) shadows.remove(k);
  addLinkShadows(tokens, notes);
});
// The replay's transport bar on the view; a seek re-simulates the telemetry's window.
app.replay.windowSteps = Math.round(telemetry.recorder.windowS / app.loop.options.dtS);
const replayBar = mountReplayBar(byId('replay', HTMLElement), byId('view', HTMLElement), app);
// The equation inspector: its Inspect buttons in the bar, X; its panel and KaTeX load on opening.
const inspector = mountInspector({
  view: byId('view', HTMLElement),
  toolbar: replayBar,
  session: app,
  charts: () => telemetry.charts,
});
// The lessons: their buttons in the bar, their panel at the top of the side panel (loaded on
// opening, or at once for a #lesson= link).
const lessons = mountLessons({
  container: byId('panel', HTMLElement),
  before: byId('compare', HTMLElement),
  toolbar: replayBar,
  link: persistence,
  driving: app,
  store: setup,
  shadows,
  charts: () => telemetry.charts,
  storage,
});
window.__sandbox = createPageHook(
  app,
  canvas,
  telemetry,
  setup,
  persistence,
  createLapsHook(laps, () => lapPanel.map.draws),
  shadows,
  inspector,
  lessons.hook,
);
app.start();
// The comparison charts (uPlot) after the first frame, as the telemetry's.
import('./telemetry/compare-charts')
  .then((cc) => {
    const charts = cc.mountCompareCharts(shadowPanel.chartsHost, shadows);
    app!.onFrame((f) => charts.frame(f.nowMs));
  })
  .catch((e: unknown) => console.error('The comparison charts failed to load:', e));
// uPlot and lil-gui load after the first frame, so that the car is on screen first; their
// columns are laid out from the start, so nothing moves when they fill in.
Promise.all([import('./telemetry/charts'), import('./ui/panel/panel')])
  .then(([charts, ui]) => {
    performance.mark('sandbox:side-loaded');
    telemetry.mount(byId('telemetry', HTMLElement), charts.mountTelemetry);
    panel.mount(byId('panel', HTMLElement), ui.mountPanel);
    performance.mark('sandbox:side-mounted');
    // The test-track lab: a button above the panel, its dialog, its worker.
    return Promise.all([import('./ui/lab/lab-panel'), import('./ui/lab/lab-watch')]).then(
      ([lab, w]) => {
        // A result's Watch button flies its run on the view, the camera following it.
        const watcher = new w.LabWatch(app!, byId('view', HTMLElement));
        window.__lab = lab.mountLab(byId('panel', HTMLElement), { source: setup, watcher });
      },
    );
  })
  .catch((e: unknown) => console.error('The telemetry and the parameter panel failed to load:', e));
