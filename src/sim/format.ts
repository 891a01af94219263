/**
 * Telemetry as text: CSV (a header row of channel names, then a row per sample) or JSON
 * (the channels with their units, then the rows). Numbers are written in the shortest form
 * that reads back to the same double, so the text is lossless and bit-identical across runs.
 */
import { CHANNELS } from 'car-physics-engine';
import { describedChannels } from 'car-physics-engine/schema';

export type TelemetryFormat = 'csv' | 'json';
export const TELEMETRY_FORMATS: readonly TelemetryFormat[] = ['csv', 'json'];

/** Writes samples as text into chunks of about `chunkChars` characters. */
export class TelemetryWriter {
  private buf: string[] = [];
  private size = 0;
  private rows = 0;

  constructor(
    readonly format: TelemetryFormat,
    private readonly emit: (chunk: string) => void,
    meta: Record<string, unknown> = {},
    private readonly chunkChars = 1 << 16,
  ) {
    if (format === 'csv') {
      this.push(`${CHANNELS.map((c) => c.name).join(',')}\n`);
    } else {
      const head = {
        ...meta,
        channels: describedChannels(),
      };
      const text = JSON.stringify(head, null, 1);
      // Open the object again to append the rows.
      this.push(`${text.slice(0, text.lastIndexOf('}')).trimEnd()},\n "rows": [\n`);
    }
  }

  private push(s: string): void {
    this.buf.push(s);
    this.size += s.length;
    if (this.size >= this.chunkChars) this.flush();
  }

  private flush(): void {
    if (this.buf.length === 0) return;
    this.emit(this.buf.join(''));
    this.buf = [];
    this.size = 0;
  }

  /** Appends one sample (all channels, in CHANNELS order). */
  write(sample: Float64Array): void {
    let line = '';
    for (let i = 0; i < sample.length; i++) {
      if (i > 0) line += ',';
      line += String(sample[i]);
    }
    if (this.format === 'csv') this.push(`${line}\n`);
    else this.push(`${this.rows > 0 ? ',\n' : ''}  [${line}]`);
    this.rows++;
  }

  /** Finishes the text and emits what is left. */
  end(): void {
    if (this.format === 'json') this.push('\n ]\n}\n');
    this.flush();
  }
}
