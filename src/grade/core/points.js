// Points are kept to hundredths wherever they are computed or shown (a scene's share of an
// exercise, a verdict, Gradescope's results, the report, the page), so every total agrees.

/** `x` rounded to two decimals. */
export const roundPoints = (x) => Math.round(x * 100) / 100;
