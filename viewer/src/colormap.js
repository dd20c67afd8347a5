// Colour ramps for values mapped to [0, 1], and categories.

// Stops of a perceptually ordered ramp from dark blue through green to yellow (our own choice
// of stops, in the spirit of viridis), interpolated linearly in sRGB.
const STOPS = [
  [0.0, [0.18, 0.05, 0.35]],
  [0.25, [0.2, 0.3, 0.6]],
  [0.5, [0.13, 0.57, 0.55]],
  [0.75, [0.37, 0.79, 0.38]],
  [1.0, [0.99, 0.91, 0.15]],
];

/** Writes the ramp's colour of t (clamped to [0, 1]) into out[at..at+2]. */
export function ramp(t, out, at) {
  const x = t > 0 ? (t < 1 ? t : 1) : 0;
  let k = 1;
  while (k < STOPS.length - 1 && x > STOPS[k][0]) k++;
  const [t0, c0] = STOPS[k - 1];
  const [t1, c1] = STOPS[k];
  const f = (x - t0) / (t1 - t0);
  out[at] = c0[0] + f * (c1[0] - c0[0]);
  out[at + 1] = c0[1] + f * (c1[1] - c0[1]);
  out[at + 2] = c0[2] + f * (c1[2] - c0[2]);
}

const CATEGORIES = [[0.95, 0.3, 0.25], [0.25, 0.6, 0.95], [0.3, 0.85, 0.4], [0.95, 0.75, 0.2], [0.7, 0.4, 0.9]];

/** A distinct colour for a small whole number (returns: 1 first, 2 second...). */
export function category(n, out, at) {
  const c = CATEGORIES[((n - 1) % CATEGORIES.length + CATEGORIES.length) % CATEGORIES.length];
  out[at] = c[0];
  out[at + 1] = c[1];
  out[at + 2] = c[2];
}
