//! The Monte Carlo random stream: wyrand per run, seeded through SplitMix64, normal
//! deviates by the Marsaglia–Tsang ziggurat (256 layers).
//!
//! The ziggurat is written here rather than taken from `rand_distr` because that one
//! evaluates `exp` and `ln` with the platform's maths library, which is not promised to
//! agree to the last bit between x86_64 and wasm32. Here the tables, the wedge test and
//! the tail all use `libm`, so a seed gives the same numbers on every target.

use std::sync::OnceLock;

/// wyrand (Wang Yi, 2019): a Weyl sequence mixed by one 64 × 64 → 128-bit multiply.
/// Period 2⁶⁴ per stream; passes BigCrush and PractRand. Chosen over PCG-64 for speed:
/// its state advances by an addition, so the streams of several runs interleave freely.
#[derive(Clone, Debug)]
struct WyRand {
    state: u64,
}

impl WyRand {
    #[inline(always)]
    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0xa076_1d64_78bd_642f);
        let t = u128::from(self.state) * u128::from(self.state ^ 0xe703_7ed1_a0b4_28db);
        ((t >> 64) as u64) ^ (t as u64)
    }
}

/// Right edge of the base layer of the 256-layer normal ziggurat.
const ZIG_R: f64 = 3.654_152_885_361_009;
/// Area of each layer (and of the base layer with its tail).
const ZIG_V: f64 = 0.004_928_673_233_99;
const LAYERS: usize = 256;

struct Tables {
    x: [f64; LAYERS + 1],
    f: [f64; LAYERS + 1],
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
        Tables { x, f }
    })
}

/// Seeded source of standard normal deviates (one per Monte Carlo run).
#[derive(Clone, Debug)]
pub struct NormalStream {
    rng: WyRand,
    tables: &'static Tables,
}

impl std::fmt::Debug for Tables {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ziggurat tables")
    }
}

/// SplitMix64 step: spreads a seed over the whole state.
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl NormalStream {
    /// The stream of run `run` of a Monte Carlo seeded with `seed`: independent of
    /// how runs are split between threads.
    pub fn new(seed: u64, run: u64) -> Self {
        let mut sm = seed ^ run.wrapping_mul(0xD1B5_4A32_D192_ED03);
        Self { rng: WyRand { state: splitmix64(&mut sm) }, tables: tables() }
    }

    /// The next raw 64-bit output.
    pub fn next_u64(&mut self) -> u64 {
        self.rng.next_u64()
    }

    /// Uniform on the open interval (0, 1).
    pub fn uniform_open01(&mut self) -> f64 {
        ((self.rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }

    /// A standard normal deviate.
    #[inline(always)]
    pub fn normal(&mut self) -> f64 {
        let t = self.tables;
        loop {
            let bits = self.rng.next_u64();
            let i = (bits & 0xff) as usize;
            // 52 high bits as a mantissa in [2, 4), shifted to [−1, 1).
            let u = f64::from_bits(0x4000_0000_0000_0000 | (bits >> 12)) - 3.0;
            let x = u * t.x[i];
            if x.abs() < t.x[i + 1] {
                return x;
            }
            if i == 0 {
                return self.tail(u < 0.0);
            }
            let y = t.f[i + 1] + (t.f[i] - t.f[i + 1]) * self.uniform_open01();
            if y < pdf(x) {
                return x;
            }
        }
    }

    /// Marsaglia's tail method beyond `ZIG_R`.
    #[cold]
    fn tail(&mut self, negative: bool) -> f64 {
        loop {
            let x = -libm::log(self.uniform_open01()) / ZIG_R;
            let y = -libm::log(self.uniform_open01());
            if 2.0 * y >= x * x {
                return if negative { -(ZIG_R + x) } else { ZIG_R + x };
            }
        }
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
        let x255 = t.x[LAYERS - 1];
        assert!(x255 > 0.0 && x255 < 0.3, "x[255] = {x255}");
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
}
