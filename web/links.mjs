// Random and extreme links for the e2e test (issue 11): every key the page reads, values that are
// huge, tiny, negative, not finite or not numbers, and unknown keys. Each link carries at least one
// entry the page must refuse, so each must show a notice. Deterministic (mulberry32 from a seed).
const KEYS = ['model', 'V', 'L', 'zeta', 'Sigma', 'K', 'B', 'kappa', 'chi', 'Vmin', 'Vmax', 'Lmin', 'Lmax',
  'speed', 'sliding', 'coupled', 'Fz', 'mus', 'mud', 'kick', 'wn', 'a', 'ktyre', 'mesh', 'tilt', 'exag',
  'waterfall', 'dim', 'rig', 'wobble'];
const VALUES = ['NaN', 'nan', 'Infinity', '-Infinity', '1e-200', '1e-170', '-1e300', '1e300', '0', '-0', '-1',
  'abc', '', '1e999', '0.3', '2', '%3Cscript%3E', '1e-4', '1e4', '1e6', '-1e-6', '0x10', '3.17', '100'];
const MODELS = ['rigid', 'brush', 'string', 'steer', 'wobbly', ''];
const BAD = ['V=1e-200', 'zeta=NaN', 'Sigma=-1', 'foo=1', 'L=abc', 'model=wobbly', 'V=-1e300', 'kappa=Infinity',
  'Vmin=9&Vmax=1', 'mesh=1e9'];

function mulberry32(a) {
  return () => {
    a |= 0; a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export function randomLinks(n, seed = 11) {
  const rnd = mulberry32(seed);
  const pick = (xs) => xs[Math.floor(rnd() * xs.length)];
  const links = [];
  for (let i = 0; i < n; i++) {
    const pairs = [];
    const m = 1 + Math.floor(rnd() * 6);
    for (let j = 0; j < m; j++) {
      const k = pick(KEYS);
      pairs.push(`${k}=${k === 'model' ? pick(MODELS) : pick(VALUES)}`);
    }
    pairs.splice(Math.floor(rnd() * (pairs.length + 1)), 0, pick(BAD));
    links.push(`#${pairs.join('&')}&n=${i}`);
  }
  return links;
}
