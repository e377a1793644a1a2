// Where does this JSON text break? JSON.parse says what went wrong but, in some engines, not
// where. This scanner walks the text by the JSON grammar and returns the offset and line of
// the first character that cannot continue it (or null when the text is valid JSON).
// Iterative (an explicit stack), so a deeply nested file cannot overflow the call stack.

export function jsonErrorPosition(text) {
  let i = 0;
  const n = text.length;
  const ws = () => { while (i < n && (text[i] === ' ' || text[i] === '\t' || text[i] === '\n' || text[i] === '\r')) i++; };
  const fail = () => ({ offset: i, line: text.slice(0, i).split('\n').length });
  const literal = (word) => { if (text.startsWith(word, i)) { i += word.length; return true; } return false; };
  const string = () => {
    if (text[i] !== '"') return false;
    i++;
    while (i < n) {
      const ch = text[i];
      if (ch === '"') { i++; return true; }
      if (ch === '\\') {
        const e = text[i + 1];
        if (e === 'u') { if (!/^[0-9a-fA-F]{4}$/.test(text.slice(i + 2, i + 6))) return false; i += 6; continue; }
        if (!'"\\/bfnrt'.includes(e) || e === undefined) return false;
        i += 2;
        continue;
      }
      if (ch < ' ') return false;
      i++;
    }
    return false;
  };
  const number = () => {
    const m = /^-?(0|[1-9]\d*)(\.\d+)?([eE][+-]?\d+)?/.exec(text.slice(i, i + 400));
    if (!m) return false;
    i += m[0].length;
    return true;
  };
  // Stack of containers: '{' or '['. `expect` is what the grammar wants next.
  const stack = [];
  let expect = 'value';
  for (;;) {
    ws();
    if (expect === 'value') {
      const ch = text[i];
      if (ch === '{') { i++; stack.push('{'); ws(); if (text[i] === '}') { i++; stack.pop(); expect = 'after'; } else expect = 'key'; continue; }
      if (ch === '[') { i++; stack.push('['); ws(); if (text[i] === ']') { i++; stack.pop(); expect = 'after'; } else expect = 'value'; continue; }
      if (!(string() || number() || literal('true') || literal('false') || literal('null'))) return fail();
      expect = 'after';
    } else if (expect === 'key') {
      if (!string()) return fail();
      ws();
      if (text[i] !== ':') return fail();
      i++;
      expect = 'value';
    } else {
      if (stack.length === 0) return i === n ? null : fail();
      const top = stack[stack.length - 1];
      if (text[i] === ',') { i++; expect = top === '{' ? 'key' : 'value'; continue; }
      if ((top === '{' && text[i] === '}') || (top === '[' && text[i] === ']')) { i++; stack.pop(); continue; }
      return fail();
    }
  }
}
