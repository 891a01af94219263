/**
 * The inspector's formula language (types.ts): parsed into a tree, typeset as TeX with the
 * symbols and again with their numbers. Grammar:
 *
 *   sum     = product { ("+" | "-") product }
 *   product = unary { ("*" | "/") unary }
 *   unary   = "-" unary | atom
 *   atom    = number | symbol | name "(" sum { "," sum } ")" | "(" sum ")"
 *
 * with `name` one of FUNCTIONS and a symbol an identifier ([A-Za-z_][A-Za-z0-9_]*).
 */

/** The functions a formula may call, with their argument counts. */
export const FUNCTIONS: Readonly<Record<string, number>> = {
  sqrt: 1,
  abs: 1,
  min: 2,
  max: 2,
  sign: 1,
  atan: 1,
  atan2: 2,
  sin: 1,
  cos: 1,
};

/** A parsed formula. */
export type ExprNode =
  | { readonly kind: 'num'; readonly value: number; readonly text: string }
  | { readonly kind: 'sym'; readonly name: string }
  | { readonly kind: 'neg'; readonly arg: ExprNode }
  | {
      readonly kind: 'bin';
      readonly op: '+' | '-' | '*' | '/';
      readonly a: ExprNode;
      readonly b: ExprNode;
    }
  | { readonly kind: 'call'; readonly fn: string; readonly args: readonly ExprNode[] }
  | { readonly kind: 'paren'; readonly arg: ExprNode };

const TOKEN = /\s*(?:(\d+(?:\.\d*)?(?:e[+-]?\d+)?)|([A-Za-z_][A-Za-z0-9_]*)|([-+*/(),]))/y;

/** Parses `src`; throws a SyntaxError naming the position of the first thing it cannot read. */
export function parseExpr(src: string): ExprNode {
  const toks: { t: 'n' | 'i' | 'p'; v: string; at: number }[] = [];
  TOKEN.lastIndex = 0;
  let at = 0;
  while (at < src.length) {
    if (src.slice(at).trim() === '') break;
    TOKEN.lastIndex = at;
    const m = TOKEN.exec(src);
    if (!m) throw new SyntaxError(`formula "${src}": cannot read from position ${at}`);
    const start = m.index + m[0].length - (m[1] ?? m[2] ?? m[3] ?? '').length;
    if (m[1] !== undefined) toks.push({ t: 'n', v: m[1], at: start });
    else if (m[2] !== undefined) toks.push({ t: 'i', v: m[2], at: start });
    else toks.push({ t: 'p', v: m[3]!, at: start });
    at = TOKEN.lastIndex;
  }
  let i = 0;
  const peek = (v: string): boolean => toks[i]?.t === 'p' && toks[i]!.v === v;
  const expect = (v: string): void => {
    if (!peek(v)) {
      const where = toks[i] ? `position ${toks[i]!.at}` : 'the end';
      throw new SyntaxError(`formula "${src}": expected "${v}" at ${where}`);
    }
    i++;
  };
  const sum = (): ExprNode => {
    let a = product();
    while (peek('+') || peek('-')) {
      const op = toks[i++]!.v as '+' | '-';
      a = { kind: 'bin', op, a, b: product() };
    }
    return a;
  };
  const product = (): ExprNode => {
    let a = unary();
    while (peek('*') || peek('/')) {
      const op = toks[i++]!.v as '*' | '/';
      a = { kind: 'bin', op, a, b: unary() };
    }
    return a;
  };
  const unary = (): ExprNode => {
    if (peek('-')) {
      i++;
      return { kind: 'neg', arg: unary() };
    }
    return atom();
  };
  const atom = (): ExprNode => {
    const tok = toks[i];
    if (!tok) throw new SyntaxError(`formula "${src}": ends where a value was expected`);
    if (tok.t === 'n') {
      i++;
      return { kind: 'num', value: Number(tok.v), text: tok.v };
    }
    if (tok.t === 'i') {
      i++;
      if (peek('(')) {
        const arity = FUNCTIONS[tok.v];
        if (arity === undefined)
          throw new SyntaxError(`formula "${src}": unknown function "${tok.v}"`);
        i++;
        const args = [sum()];
        while (peek(',')) {
          i++;
          args.push(sum());
        }
        expect(')');
        if (args.length !== arity)
          throw new SyntaxError(`formula "${src}": ${tok.v} takes ${arity} argument(s)`);
        return { kind: 'call', fn: tok.v, args };
      }
      if (FUNCTIONS[tok.v] !== undefined)
        throw new SyntaxError(`formula "${src}": "${tok.v}" is a function, not a symbol`);
      return { kind: 'sym', name: tok.v };
    }
    if (tok.v === '(') {
      i++;
      const arg = sum();
      expect(')');
      return { kind: 'paren', arg };
    }
    throw new SyntaxError(`formula "${src}": unexpected "${tok.v}" at position ${tok.at}`);
  };
  const tree = sum();
  if (i < toks.length)
    throw new SyntaxError(
      `formula "${src}": unexpected "${toks[i]!.v}" at position ${toks[i]!.at}`,
    );
  return tree;
}

/** Every symbol the tree uses, in order of first use. */
export function symbolsOf(node: ExprNode, out: string[] = []): string[] {
  switch (node.kind) {
    case 'sym':
      if (!out.includes(node.name)) out.push(node.name);
      break;
    case 'neg':
    case 'paren':
      symbolsOf(node.arg, out);
      break;
    case 'bin':
      symbolsOf(node.a, out);
      symbolsOf(node.b, out);
      break;
    case 'call':
      for (const a of node.args) symbolsOf(a, out);
      break;
    case 'num':
      break;
  }
  return out;
}

/** A number for TeX: four significant digits, powers of ten as ×10ⁿ, no trailing zeros. */
export function texNumber(v: number): string {
  if (v === 0) return '0';
  if (!Number.isFinite(v)) return String(v);
  const a = Math.abs(v);
  if (a >= 1e-3 && a < 1e6) {
    const digits =
      a >= 1000 ? 0 : a >= 100 ? 1 : a >= 10 ? 2 : a >= 1 ? 3 : 4 + Math.floor(-Math.log10(a));
    let s = v.toFixed(Math.min(digits, 8));
    if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
    return s === '-0' ? '0' : s;
  }
  const [m, e] = v.toExponential(3).split('e');
  const mant = m!.replace(/\.?0+$/, '');
  return `${mant}\\times10^{${Number(e)}}`;
}

const FN_TEX: Readonly<Record<string, string>> = {
  sqrt: '\\sqrt',
  abs: '',
  min: '\\min',
  max: '\\max',
  sign: '\\operatorname{sign}',
  atan: '\\arctan',
  atan2: '\\operatorname{atan2}',
  sin: '\\sin',
  cos: '\\cos',
};

/**
 * The tree typeset. `leaf` gives each symbol's TeX (its name, or its number in brackets when
 * negative, for the line with the numbers).
 */
export function toTex(node: ExprNode, leaf: (name: string) => string): string {
  const go = (n: ExprNode): string => {
    switch (n.kind) {
      case 'num':
        return texNumber(n.value);
      case 'sym':
        return leaf(n.name);
      case 'paren':
        return `\\left(${go(n.arg)}\\right)`;
      case 'neg':
        return `-${n.arg.kind === 'bin' && (n.arg.op === '+' || n.arg.op === '-') ? `\\left(${go(n.arg)}\\right)` : go(n.arg)}`;
      case 'bin':
        if (n.op === '/') return `\\frac{${go(strip(n.a))}}{${go(strip(n.b))}}`;
        if (n.op === '*') return `${go(n.a)} \\cdot ${go(n.b)}`;
        return `${go(n.a)} ${n.op} ${n.b.kind === 'neg' ? `\\left(${go(n.b)}\\right)` : go(n.b)}`;
      case 'call': {
        const args = n.args.map(go);
        if (n.fn === 'sqrt') return `\\sqrt{${args[0]}}`;
        if (n.fn === 'abs') return `\\left\\lvert ${args[0]} \\right\\rvert`;
        return `${FN_TEX[n.fn]}\\left(${args.join(',\\ ')}\\right)`;
      }
    }
  };
  return go(node);
}

/** A bracket that a fraction makes needless. */
function strip(n: ExprNode): ExprNode {
  return n.kind === 'paren' ? n.arg : n;
}

/**
 * The tree's value with each symbol's number from `value`, in IEEE doubles in the order the
 * tree writes (for the sums that the step does not keep: the inspector's only own arithmetic).
 */
export function evalExpr(node: ExprNode, value: (name: string) => number): number {
  switch (node.kind) {
    case 'num':
      return node.value;
    case 'sym':
      return value(node.name);
    case 'paren':
      return evalExpr(node.arg, value);
    case 'neg':
      return -evalExpr(node.arg, value);
    case 'bin': {
      const a = evalExpr(node.a, value);
      const b = evalExpr(node.b, value);
      return node.op === '+' ? a + b : node.op === '-' ? a - b : node.op === '*' ? a * b : a / b;
    }
    case 'call': {
      const [a, b] = node.args.map((n) => evalExpr(n, value)) as [number, number];
      switch (node.fn) {
        case 'sqrt':
          return Math.sqrt(a);
        case 'abs':
          return Math.abs(a);
        case 'min':
          return Math.min(a, b);
        case 'max':
          return Math.max(a, b);
        case 'sign':
          return Math.sign(a);
        case 'atan':
          return Math.atan(a);
        case 'atan2':
          return Math.atan2(a, b);
        case 'sin':
          return Math.sin(a);
        default:
          return Math.cos(a);
      }
    }
  }
}
