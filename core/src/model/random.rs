//! The Monte Carlo random stream: two wyrand generators per run, seeded through
//! SplitMix64, normal deviates by the Marsaglia–Tsang ziggurat (256 layers).
//!
//! Deviate `k` of a run is decided by the `k`-th output of the run's *main* wyrand
//! alone whenever that candidate falls inside its layer's rectangle (98.8 % of the
//! time). The rare rest of the trial (the wedge test, the tail) and any further trials
//! draw from the run's *spare* wyrand. Each trial is still an independent ziggurat trial,
//! so the deviates are exactly normal; and since every deviate uses exactly one main
//! output, a block of deviates can be computed as a straight loop over a block of main
//! outputs (which vectorises across runs), with the few rejected slots fixed up
//! afterwards, in order, from the spare stream: [`fill_normals`] gives the same bits as
//! calling [`NormalStream::normal`] deviate by deviate.
//!
//! The ziggurat is written here rather than taken from `rand_distr` because that one
//! evaluates `exp` and `ln` with the platform's maths library, which is not promised to
//! agree to the last bit between x86_64 and wasm32. Here the tables, the wedge test and
//! the tail all use `libm`, and the rest is integer and IEEE arithmetic, so a seed gives
//! the same numbers on every target.

use std::sync::OnceLock;

/// wyrand (Wang Yi, 2019): a Weyl sequence mixed by one 64 × 64 → 128-bit multiply.
/// Period 2⁶⁴ per stream; passes BigCrush and PractRand. Chosen over PCG-64 for speed:
/// its state advances by an addition, so the streams of several runs interleave freely.
#[derive(Clone, Copy, Debug)]
struct WyRand {
    state: u64,
}

/// wyrand's output for the state after the step.
#[inline(always)]
fn wy_mix(state: u64) -> u64 {
    let t = u128::from(state) * u128::from(state ^ 0xe703_7ed1_a0b4_28db);
    ((t >> 64) as u64) ^ (t as u64)
}

/// wyrand's state increment.
const WY_STEP: u64 = 0xa076_1d64_78bd_642f;

impl WyRand {
    #[inline(always)]
    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(WY_STEP);
        wy_mix(self.state)
    }

    /// Uniform on the open interval (0, 1).
    #[inline(always)]
    fn uniform_open01(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }
}

/// Right edge of the base layer of the 256-layer normal ziggurat.
const ZIG_R: f64 = 3.654_152_885_361_009;
/// Area of each layer (and of the base layer with its tail).
const ZIG_V: f64 = 0.004_928_673_233_99;
const LAYERS: usize = 256;

struct Tables {
    /// `(x[i], x[i + 1])`: the layer's edge and the next one up, side by side so that
    /// the fast path reads one 16-byte entry.
    edges: [[f64; 2]; LAYERS],
    f: [f64; LAYERS + 1],
    /// `x[i]² / 2`, the exponent of the density at the layer edges.
    half_sq: [f64; LAYERS + 1],
}

fn pdf(x: f64) -> f64 {
    libm::exp(-0.5 * x * x)
}

fn tables() -> &'static Tables {
    static TABLES: OnceLock<Tables> = OnceLock::new();
    TABLES.get_or_init(|| {
        let mut x = [0.0; LAYERS + 1];
        x[0] = ZIG_V / pdf(ZIG_R);
        x[1] = ZIG_R;
        for i in 2..LAYERS {
            x[i] = libm::sqrt(-2.0 * libm::log(ZIG_V / x[i - 1] + pdf(x[i - 1])));
        }
        x[LAYERS] = 0.0;
        let mut f = [0.0; LAYERS + 1];
        for (fi, &xi) in f.iter_mut().zip(&x) {
            *fi = pdf(xi);
        }
        let edges = std::array::from_fn(|i| [x[i], x[i + 1]]);
        let half_sq = x.map(|xi| 0.5 * xi * xi);
        Tables { edges, f, half_sq }
    })
}

impl std::fmt::Debug for Tables {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ziggurat tables")
    }
}

/// `y < pdf(x)` for a point of the wedge of layer `i ≥ 1` (`x[i+1] ≤ |x| < x[i]`,
/// `f[i] < y < f[i+1]`): the same answer as evaluating the density, which is only
/// evaluated when two cheap bounds of it do not decide. In `a = x²/2` the density
/// `exp(−a)` is convex, so it lies above its tangents at the layer's edges and below the
/// chord between them; the margins (10⁻⁹ relative) are far wider than any rounding.
#[inline(always)]
fn under_curve(t: &Tables, i: usize, x: f64, y: f64) -> bool {
    let a = 0.5 * x * x;
    let (a_lo, a_hi) = (t.half_sq[i + 1], t.half_sq[i]);
    let (f_lo, f_hi) = (t.f[i], t.f[i + 1]); // density at x[i] (low) and at x[i + 1] (high)
    let tangents = (f_lo * (1.0 + (a_hi - a))).max(f_hi * (1.0 - (a - a_lo)));
    if y < tangents * (1.0 - 1e-9) {
        return true;
    }
    let chord = f_hi + (f_lo - f_hi) * ((a - a_lo) / (a_hi - a_lo));
    if y >= chord * (1.0 + 1e-9) {
        return false;
    }
    y < pdf(x)
}

/// The candidate of a 64-bit word: layer `i` from the low 8 bits, `x = u·x[i]` with `u`
/// in [−1, 1) from the high 52 bits; `accepted` when it lies inside the layer's rectangle.
#[inline(always)]
fn candidate(t: &Tables, bits: u64) -> (f64, bool) {
    let [xi, xnext] = t.edges[(bits & 0xff) as usize];
    // 52 high bits as a mantissa in [2, 4), shifted to [−1, 1).
    let u = f64::from_bits(0x4000_0000_0000_0000 | (bits >> 12)) - 3.0;
    let x = u * xi;
    (x, x.abs() < xnext)
}

/// Seeded source of standard normal deviates (one per Monte Carlo run).
#[derive(Clone, Debug)]
pub struct NormalStream {
    main: WyRand,
    spare: WyRand,
    tables: &'static Tables,
}

/// SplitMix64 step: spreads a seed over the whole state.
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of the random stream of error source `index` ≥ 1 of a scenario seeded with
/// `seed` (source 0 draws from the scenario's own stream, as before there were lists):
/// every source has its own stream, so adding a source changes no other source's draws.
pub fn source_seed(seed: u64, index: usize) -> u64 {
    let mut sm = seed ^ (index as u64).wrapping_mul(0xA076_1D64_78BD_642F);
    splitmix64(&mut sm)
}

impl NormalStream {
    /// The stream of run `run` of a Monte Carlo seeded with `seed`: independent of
    /// how runs are split between threads.
    pub fn new(seed: u64, run: u64) -> Self {
        let mut sm = seed ^ run.wrapping_mul(0xD1B5_4A32_D192_ED03);
        let main = WyRand { state: splitmix64(&mut sm) };
        let spare = WyRand { state: splitmix64(&mut sm) };
        Self { main, spare, tables: tables() }
    }

    /// The next raw 64-bit output of the main generator.
    pub fn next_u64(&mut self) -> u64 {
        self.main.next_u64()
    }

    /// Uniform on the open interval (0, 1), from the main generator.
    pub fn uniform_open01(&mut self) -> f64 {
        self.main.uniform_open01()
    }

    /// A standard normal deviate.
    #[inline(always)]
    pub fn normal(&mut self) -> f64 {
        let bits = self.main.next_u64();
        let (x, accepted) = candidate(self.tables, bits);
        if accepted { x } else { self.finish(bits) }
    }

    /// The rest of a trial whose main candidate `bits` fell outside its rectangle, and
    /// the further trials, all from the spare generator.
    #[cold]
    #[inline(never)]
    fn finish(&mut self, mut bits: u64) -> f64 {
        let t = self.tables;
        loop {
            let i = (bits & 0xff) as usize;
            let (x, accepted) = candidate(t, bits);
            if accepted {
                return x;
            }
            if i == 0 {
                return self.tail(x < 0.0);
            }
            let y = t.f[i + 1] + (t.f[i] - t.f[i + 1]) * self.spare.uniform_open01();
            if under_curve(t, i, x, y) {
                return x;
            }
            bits = self.spare.next_u64();
        }
    }

    /// Marsaglia's tail method beyond `ZIG_R`, from the spare generator.
    #[cold]
    fn tail(&mut self, negative: bool) -> f64 {
        loop {
            let x = -libm::log(self.spare.uniform_open01()) / ZIG_R;
            let y = -libm::log(self.spare.uniform_open01());
            if 2.0 * y >= x * x {
                return if negative { -(ZIG_R + x) } else { ZIG_R + x };
            }
        }
    }
}

/// Rows of deviates computed per pass of [`fill_normals`].
const FILL_ROWS: usize = 32;

/// `out[k][l] = scale ·` (the next standard normal deviate of `streams[l]`), row `k`
/// after row `k − 1`: the same bits as calling [`NormalStream::normal`] lane by lane
/// in row order, but computed a block of rows at a time so that the loop vectorises
/// across the lanes (`L` runs side by side).
///
/// Kept for the `normal deviates` bench, which measures it against one deviate at a time:
/// on x86_64 it is the slower of the two (wyrand's 128-bit multiply does not vectorise),
/// so the Monte Carlo draws one at a time.
pub fn fill_normals<const L: usize>(streams: &mut [NormalStream; L], scale: f64, out: &mut [[f64; L]]) {
    let Some(first) = streams.first() else {
        return;
    };
    let t = first.tables;
    let mut state: [u64; L] = std::array::from_fn(|l| streams[l].main.state);
    let mut bits = [[0u64; L]; FILL_ROWS];
    let mut rejected = [[false; L]; FILL_ROWS];
    for block in out.chunks_mut(FILL_ROWS) {
        let rows = block.len();
        for row in bits.iter_mut().take(rows) {
            for (b, s) in row.iter_mut().zip(state.iter_mut()) {
                *s = s.wrapping_add(WY_STEP);
                *b = wy_mix(*s);
            }
        }
        let mut any = false;
        for ((o, b), r) in block.iter_mut().zip(&bits).zip(rejected.iter_mut()) {
            for l in 0..L {
                let (x, accepted) = candidate(t, b[l]);
                o[l] = x;
                r[l] = !accepted;
                any |= !accepted;
            }
        }
        if any {
            // Rare (1.2 % of slots): finish those trials in row order, lane by lane.
            for ((o, b), r) in block.iter_mut().zip(&bits).zip(&rejected) {
                for l in 0..L {
                    if r[l] {
                        o[l] = streams[l].finish(b[l]);
                    }
                }
            }
        }
        for o in block.iter_mut() {
            for x in o.iter_mut() {
                *x *= scale;
            }
        }
    }
    for (s, st) in streams.iter_mut().zip(state) {
        s.main.state = st;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ziggurat_layers_close_at_zero() {
        // The recursion must land on the top of the curve: the last computed edge is
        // tiny and the area of the top layer equals the others.
        let t = tables();
        let x255 = t.edges[LAYERS - 1][0];
        assert!(x255 > 0.0 && x255 < 0.3, "x[255] = {x255}");
        assert_eq!(t.edges[LAYERS - 1][1], 0.0);
        let top_area = x255 * (1.0 - pdf(x255));
        assert!((top_area - ZIG_V).abs() < 1e-9, "top layer area {top_area}");
    }

    #[test]
    fn raw_stream_matches_an_independent_implementation() {
        // SplitMix64 seeding and wyrand, re-implemented in Python from their published definitions.
        let mut a = NormalStream::new(1, 0);
        assert_eq!(
            [a.next_u64(), a.next_u64(), a.next_u64()],
            [10_988_358_893_986_739_035, 9_408_502_731_514_849_100, 979_865_741_328_357_502]
        );
        let mut b = NormalStream::new(7, 3);
        assert_eq!(
            [b.next_u64(), b.next_u64(), b.next_u64()],
            [13_365_943_266_779_788_548, 17_225_259_157_064_375_146, 18_013_595_006_479_055_897]
        );
    }

    #[test]
    fn streams_depend_on_seed_and_run() {
        let a = NormalStream::new(1, 0).normal();
        assert_ne!(a, NormalStream::new(1, 1).normal());
        assert_ne!(a, NormalStream::new(2, 0).normal());
        assert_eq!(a, NormalStream::new(1, 0).normal());
    }

    #[test]
    fn wedge_bounds_decide_as_the_density_does() {
        // Points of every wedge, uniform and crowded near the curve, where a bound that
        // was not safe would show.
        let t = tables();
        let mut rng = NormalStream::new(3, 1);
        let mut decided = [0usize; 2];
        for i in 1..LAYERS {
            let [xi, xnext] = t.edges[i];
            for k in 0..4000 {
                let x = xnext + (xi - xnext) * rng.uniform_open01();
                let y = if k % 2 == 0 {
                    t.f[i + 1] + (t.f[i] - t.f[i + 1]) * rng.uniform_open01()
                } else {
                    pdf(x) * (1.0 + 1e-8 * (2.0 * rng.uniform_open01() - 1.0))
                };
                let want = y < pdf(x);
                assert_eq!(under_curve(t, i, x, y), want, "layer {i}, x {x}, y {y}");
                assert_eq!(under_curve(t, i, -x, y), want);
                decided[usize::from(want)] += 1;
            }
        }
        assert!(decided[0] > 1000 && decided[1] > 1000, "{decided:?}");
    }

    #[test]
    fn block_fill_gives_the_bits_of_one_deviate_at_a_time() {
        // Enough rows for many rejections, the tail included, and a ragged last block.
        const L: usize = 5;
        let rows = 20_011;
        let mut lanes: [NormalStream; L] = std::array::from_fn(|l| NormalStream::new(9, 100 + l as u64));
        let mut one: [NormalStream; L] = lanes.clone();
        let mut block = vec![[0.0; L]; rows];
        fill_normals(&mut lanes, 0.75, &mut block[..7]);
        fill_normals(&mut lanes, 0.75, &mut block[7..]);
        let mut tails = 0;
        for row in &block {
            for (l, &x) in row.iter().enumerate() {
                let want = 0.75 * one[l].normal();
                assert_eq!(x.to_bits(), want.to_bits());
                tails += usize::from(want.abs() > 0.75 * ZIG_R);
            }
        }
        assert!(tails > 0, "no tail deviate drawn");
        // The streams go on in step too.
        for (a, b) in lanes.iter_mut().zip(one.iter_mut()) {
            assert_eq!(a.normal().to_bits(), b.normal().to_bits());
        }
    }
}
