/**
 * The page's side of the lab's worker: starts a job, hands its messages to the caller, and
 * cancels it by terminating the worker (a new one is made for the next job). The worker is
 * made by a factory, so that tests can hand in a fake one.
 */
import type { LabJobMessage, LabJobRequest, LabWarmRequest } from '../../lab/lab-job';
import type { LabSetup } from '../../lab/lab';

/** The part of a Worker the runner uses. */
export interface LabWorkerLike {
  onmessage: ((e: MessageEvent<LabJobMessage>) => void) | null;
  onerror: ((e: ErrorEvent) => void) | null;
  postMessage(m: LabJobRequest | LabWarmRequest): void;
  terminate(): void;
}

/** What a job tells its caller. */
export interface LabJobHandlers {
  /** Every message of the job, in order (progress, reports, done or error). */
  onMessage(m: LabJobMessage): void;
  /** The worker itself failed (it did not load, or threw): the job is over. */
  onFailure(message: string): void;
}

/** The page's lab worker (Vite bundles the module worker from this URL). */
export function createLabWorker(): LabWorkerLike {
  return new Worker(new URL('../../lab/lab-worker.ts', import.meta.url), {
    type: 'module',
    name: 'test-track lab',
  }) as unknown as LabWorkerLike;
}

/** Runs one lab job at a time in a worker. */
export class LabRunner {
  private worker: LabWorkerLike | null = null;
  private jobId = 0;
  private runningValue = false;

  constructor(private readonly makeWorker: () => LabWorkerLike = createLabWorker) {}

  /** Whether a job is under way. */
  get running(): boolean {
    return this.runningValue;
  }

  /**
   * Makes the worker now, if there is none, and has it compile its code on `setup`
   * (../lab/lab-job.ts, warming), so that the next job starts warm. Quiet: a worker that
   * cannot be made is reported by the job that needs it.
   */
  warm(setup: LabSetup): void {
    if (this.worker) return;
    try {
      this.worker = this.makeWorker();
    } catch {
      return;
    }
    this.worker.postMessage({ kind: 'warm', setup });
  }

  /** Starts a job (cancelling one under way); returns its id. */
  run(tests: LabJobRequest['tests'], setups: LabJobRequest['setups'], h: LabJobHandlers): number {
    if (this.runningValue) this.cancel();
    const jobId = ++this.jobId;
    let worker: LabWorkerLike;
    try {
      worker = this.worker ?? this.makeWorker();
    } catch (e) {
      h.onFailure(`The lab could not start its worker: ${e instanceof Error ? e.message : e}`);
      return jobId;
    }
    this.worker = worker;
    this.runningValue = true;
    worker.onmessage = (e) => {
      const m = e.data;
      if (m.jobId !== jobId) return;
      if (m.kind === 'done' || m.kind === 'error') this.runningValue = false;
      h.onMessage(m);
    };
    worker.onerror = (e) => {
      this.runningValue = false;
      this.drop();
      h.onFailure(`The lab's worker failed: ${e.message || 'it could not be loaded'}`);
    };
    worker.postMessage({ kind: 'run', jobId, tests, setups });
    return jobId;
  }

  /** Stops the job under way (terminates the worker); nothing more is heard from it. */
  cancel(): void {
    this.runningValue = false;
    this.drop();
  }

  private drop(): void {
    const w = this.worker;
    this.worker = null;
    if (!w) return;
    w.onmessage = null;
    w.onerror = null;
    w.terminate();
  }
}
