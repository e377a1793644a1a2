// src/scene/json-error.js: where JSON text breaks, offsets counted by hand, and valid or not
// exactly where JSON.parse (the engine's own parser) says so.
import { describe, it, expect } from 'vitest';
import { jsonErrorPosition } from '../../src/scene/json-error.js';

describe('jsonErrorPosition', () => {
  it('is null for valid JSON of every kind', () => {
    for (const text of ['{}', '[]', ' 0 ', '-1.5e+3', '"a\\u00e9\\n"', 'true', 'null', '{"a": [1, {"b": false}], "c": "d"}\n']) {
      expect(jsonErrorPosition(text), text).toBeNull();
    }
  });

  it('points at the first character that cannot continue the text', () => {
    expect(jsonErrorPosition('{"a": 1,}')).toEqual({ offset: 8, line: 1 }); // the } after a comma
    expect(jsonErrorPosition('[1,\n2,\n]')).toEqual({ offset: 7, line: 3 });
    expect(jsonErrorPosition('{} x')).toEqual({ offset: 3, line: 1 }); // text after the value
    expect(jsonErrorPosition('{"a" 1}')).toEqual({ offset: 5, line: 1 }); // no colon
    expect(jsonErrorPosition('{a: 1}')).toEqual({ offset: 1, line: 1 }); // unquoted key
    expect(jsonErrorPosition("['x']")).toEqual({ offset: 1, line: 1 }); // single quotes
    expect(jsonErrorPosition('[01]')).toEqual({ offset: 2, line: 1 }); // a leading zero ends the number
    expect(jsonErrorPosition('')).toEqual({ offset: 0, line: 1 });
  });

  it('agrees with JSON.parse on whether the text is valid', () => {
    const texts = ['{"a":1}', '{"a":1', '[1,2,]', '[1 2]', '"\\x"', '"tab\there"', '[.5]', '[1.]', '[-]', '[1e5]', '{"a":{"b":[]}}', '[nul]', '[true false]', '\t[ ]\r\n'];
    for (const text of texts) {
      let valid = true;
      try { JSON.parse(text); } catch { valid = false; }
      expect(jsonErrorPosition(text) === null, JSON.stringify(text)).toBe(valid);
    }
  });

  it('walks deep nesting without overflowing the stack', () => {
    const depth = 200000;
    expect(jsonErrorPosition('['.repeat(depth) + ']'.repeat(depth))).toBeNull();
    expect(jsonErrorPosition('['.repeat(depth))).toEqual({ offset: depth, line: 1 });
  });
});
