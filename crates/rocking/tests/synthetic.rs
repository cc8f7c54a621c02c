//! Synthetic ground motions: spectrum, determinism, scaling and validation.

use rocking::excitation::synthetic::{CloughPenzien, Envelope, Synthetic, MAX_STEPS};
use rocking::excitation::GroundMotion;
use rocking::ModelError;
use std::f64::consts::PI;

// ---------------------------------------------------------------------------------------
// An independent ChaCha20 (D. J. Bernstein, "ChaCha, a variant of Salsa20", 2008: 20 rounds,
// 64-bit block counter in words 12–13, 64-bit nonce/stream in words 14–15, here zero).

struct ChaCha20 {
    key: [u32; 8],
    counter: u64,
    block: [u32; 16],
    index: usize,
}

impl ChaCha20 {
    fn new(key_bytes: [u8; 32]) -> Self {
        let key = std::array::from_fn(|i| u32::from_le_bytes(key_bytes[4 * i..4 * i + 4].try_into().unwrap()));
        ChaCha20 {
            key,
            counter: 0,
            block: [0; 16],
            index: 16,
        }
    }

    fn from_seed_u64(seed: u64) -> Self {
        let mut k = [0u8; 32];
        k[..8].copy_from_slice(&seed.to_le_bytes());
        ChaCha20::new(k)
    }

    fn refill(&mut self) {
        let c = [0x6170_7865, 0x3320_646e, 0x7962_2d32, 0x6b20_6574];
        let mut s = [0u32; 16];
        s[..4].copy_from_slice(&c);
        s[4..12].copy_from_slice(&self.key);
        s[12] = self.counter as u32;
        s[13] = (self.counter >> 32) as u32;
        let input = s;
        fn qr(s: &mut [u32; 16], a: usize, b: usize, c: usize, d: usize) {
            s[a] = s[a].wrapping_add(s[b]);
            s[d] = (s[d] ^ s[a]).rotate_left(16);
            s[c] = s[c].wrapping_add(s[d]);
            s[b] = (s[b] ^ s[c]).rotate_left(12);
            s[a] = s[a].wrapping_add(s[b]);
            s[d] = (s[d] ^ s[a]).rotate_left(8);
            s[c] = s[c].wrapping_add(s[d]);
            s[b] = (s[b] ^ s[c]).rotate_left(7);
        }
        for _ in 0..10 {
            qr(&mut s, 0, 4, 8, 12);
            qr(&mut s, 1, 5, 9, 13);
            qr(&mut s, 2, 6, 10, 14);
            qr(&mut s, 3, 7, 11, 15);
            qr(&mut s, 0, 5, 10, 15);
            qr(&mut s, 1, 6, 11, 12);
            qr(&mut s, 2, 7, 8, 13);
            qr(&mut s, 3, 4, 9, 14);
        }
        for i in 0..16 {
            self.block[i] = s[i].wrapping_add(input[i]);
        }
        self.counter += 1;
        self.index = 0;
    }

    fn next_u32(&mut self) -> u32 {
        if self.index == 16 {
            self.refill();
        }
        self.index += 1;
        self.block[self.index - 1]
    }

    /// Two consecutive words, the first as the low half (the documented reading).
    fn next_u64(&mut self) -> u64 {
        let lo = self.next_u32() as u64;
        let hi = self.next_u32() as u64;
        lo | (hi << 32)
    }
}

#[test]
fn independent_chacha20_matches_the_rfc_vector_and_rand_chacha() {
    // RFC 8439 (7539) §A.1 test vector #1: all-zero key and nonce, block counter 0; its first
    // keystream bytes 76 b8 e0 ad a0 f1 3d 90 40 5d 6a e5 53 86 bd 28 as little-endian words.
    let mut c = ChaCha20::new([0; 32]);
    let first: Vec<u32> = (0..4).map(|_| c.next_u32()).collect();
    assert_eq!(first, [0xade0_b876, 0x903d_f1a0, 0xe56a_5d40, 0x28bd_8653]);
    // The crate's generator, keyed as documented, gives the same 64-bit words (across several
    // of its internal 4-block buffers).
    use rand_chacha::rand_core::{RngCore, SeedableRng};
    let mut k = [0u8; 32];
    k[..8].copy_from_slice(&1u64.to_le_bytes());
    let mut theirs = rand_chacha::ChaCha20Rng::from_seed(k);
    let mut ours = ChaCha20::from_seed_u64(1);
    for i in 0..1000 {
        assert_eq!(theirs.next_u64(), ours.next_u64(), "word {i}");
    }
}

// ---------------------------------------------------------------------------------------
// The documented transform, written again from the module documentation with closed-form
// (under-damped) filter maps and the platform's `ln`, for the firm-soil defaults.

struct Map {
    phi: [[f64; 2]; 2],
    g0: [f64; 2],
    g1: [f64; 2],
}

/// s̈ + 2ζωṡ + ω²s = f over Δt, ζ < 1: Φ = e^{AΔt} in closed form, Γ₀ = A⁻¹(Φ − I)B,
/// Γ₁ = A⁻¹(Γ₀/Δt − B) (the piecewise-linear-input term), B = (0, 1).
fn closed_form_map(w: f64, z: f64, dt: f64) -> Map {
    let wd = w * (1.0 - z * z).sqrt();
    let (ex, c, s) = ((-z * w * dt).exp(), (wd * dt).cos(), (wd * dt).sin());
    let phi = [
        [ex * (c + z * w / wd * s), ex * s / wd],
        [-ex * w * w * s / wd, ex * (c - z * w / wd * s)],
    ];
    let ainv = |v: [f64; 2]| [-2.0 * z / w * v[0] - v[1] / (w * w), v[0]];
    let g0 = ainv([phi[0][1], phi[1][1] - 1.0]);
    let g1 = ainv([g0[0] / dt, g0[1] / dt - 1.0]);
    Map { phi, g0, g1 }
}

fn independent_stationary(seed: u64, n: usize) -> Vec<f64> {
    let dt = 0.005;
    let (wg, zg, wf, zf) = (15.0, 0.6, 1.5, 0.6);
    let mut rng = ChaCha20::from_seed_u64(seed);
    let mut queue: Vec<f64> = Vec::new();
    let mut normal = move || {
        if queue.is_empty() {
            loop {
                let v1 = 2.0 * ((rng.next_u64() >> 11) as f64 / 9_007_199_254_740_992.0) - 1.0;
                let v2 = 2.0 * ((rng.next_u64() >> 11) as f64 / 9_007_199_254_740_992.0) - 1.0;
                let s = v1 * v1 + v2 * v2;
                if s > 0.0 && s < 1.0 {
                    let f = (-2.0 * s.ln() / s).sqrt();
                    queue.push(v2 * f);
                    queue.push(v1 * f);
                    break;
                }
            }
        }
        queue.pop().unwrap()
    };
    let g = closed_form_map(wg, zg, dt);
    let h = closed_form_map(wf, zf, dt);
    // Warm-up ⌈12/(σ_min Δt)⌉, σ_min = ζf ωf = 0.9 1/s for firm soil: ⌈2666.67⌉.
    let warmup = 2667;
    let total = warmup + n;
    let zs: Vec<f64> = (0..total + 1).map(|_| normal()).collect();
    let sw = (2.0 * PI / dt).sqrt();
    let (mut q, mut p, mut a_prev) = ([0.0_f64; 2], [0.0_f64; 2], 0.0);
    let mut y = vec![0.0];
    for j in 0..total - 1 {
        let u = sw * (zs[j] + 22.0 * zs[j + 1] + zs[j + 2]) / 24.0;
        q = [
            g.phi[0][0] * q[0] + g.phi[0][1] * q[1] + g.g0[0] * u,
            g.phi[1][0] * q[0] + g.phi[1][1] * q[1] + g.g0[1] * u,
        ];
        let a = wg * wg * q[0] + 2.0 * zg * wg * q[1];
        let f = |i: usize| h.phi[i][0] * p[0] + h.phi[i][1] * p[1] + h.g0[i] * a_prev + h.g1[i] * (a - a_prev);
        p = [f(0), f(1)];
        a_prev = a;
        y.push(a - wf * wf * p[0] - 2.0 * zf * wf * p[1]);
    }
    y[warmup..].to_vec()
}

#[test]
fn seed_1_matches_an_independent_evaluation_of_the_documented_transform() {
    // The library uses its own ln and a Taylor-series matrix exponential; this uses the
    // platform's ln and closed-form filter maps. They differ only by rounding: the maps
    // agree to ~1e-12 relative, ln to an ulp, and the stable filters do not amplify it, so
    // 1e-9 of the series' peak is ample while any change of the transform (order of the
    // normals, kernel, holds, warm-up, key layout) changes the values at O(1).
    let s = Synthetic::new(1, 1.0, 1.0).unwrap();
    let ours = s.stationary().unwrap();
    let theirs = independent_stationary(1, ours.len());
    let peak = theirs.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    assert!(peak > 1.0);
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        assert!((a - b).abs() <= 1e-9 * peak, "sample {i}: {a} vs {b}");
    }
    // And the first few values in particular.
    for i in 0..5 {
        assert!((ours[i] - theirs[i]).abs() <= 1e-9 * peak);
    }
}

#[test]
fn same_seed_is_bit_identical_and_different_seeds_differ() {
    let a = Synthetic::new(42, 2.0, 10.0).unwrap();
    let (x, y) = (a.generate().unwrap(), a.generate().unwrap());
    let xs: Vec<u64> = x.samples().map(f64::to_bits).collect();
    let ys: Vec<u64> = y.samples().map(f64::to_bits).collect();
    assert_eq!(xs, ys);
    let s1: Vec<u64> = a.stationary().unwrap().iter().map(|v| v.to_bits()).collect();
    let s2: Vec<u64> = a.stationary().unwrap().iter().map(|v| v.to_bits()).collect();
    assert_eq!(s1, s2);
    let b = Synthetic { seed: 43, ..a };
    let zs = b.stationary().unwrap();
    let differ = a.stationary().unwrap().iter().zip(&zs).filter(|(p, q)| p != q).count();
    assert_eq!(differ, zs.len(), "seeds 42 and 43 should share no sample");
}

// ---------------------------------------------------------------------------------------
// The spectrum.

fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -2.0 * PI / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (wr, wi) = ((ang * k as f64).cos(), (ang * k as f64).sin());
                let (a, b) = (start + k, start + k + len / 2);
                let (xr, xi) = (re[b] * wr - im[b] * wi, re[b] * wi + im[b] * wr);
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
        }
        len <<= 1;
    }
}

#[test]
fn ensemble_periodogram_matches_the_clough_penzien_spectrum() {
    // 128 stationary realisations (seeds 1000–1127) of N = 8192 samples at 0.005 s
    // (40.96 s, bins of 1/40.96 Hz), Hann window, two-sided estimate
    // P(ω_k) = Δt |Σ w_n y_n e^{−iω_k t_n}|² / (2π Σ w_n²), compared with S(ω_k) for S0 = 1.
    //
    // Tolerance. For a Gaussian process each windowed ordinate is S·χ²₂/2 (relative SD 1);
    // the Hann window correlates neighbouring ordinates by (2/3)² and (1/6)² at lags 1 and 2,
    // so the mean of M ordinates has variance ≈ (1 + 2·4/9 + 2/36)/M = 1.94/M. A 1 Hz band
    // holds M = 41 ordinates: relative SE √(1.94/41/128) = 1.9 %, and 8 % is 4.2 SE for each
    // of the 20 bands (chance that any of them fails for random seeds ≈ 20·3e-5 = 5e-4).
    // The whole 0.5–20.5 Hz range (M = 800) has SE 0.44 %: 2 % is 4.5 SE. The biases are far
    // smaller: the discretisation's is below 0.06 % (unit test `sampled_spectrum_is_clough_
    // penzien`) and the window's smoothing, ½ (S''/S) / (3 T²) for a Hann window of length
    // T = 40.96 s, is below 1e-4 from 0.5 Hz up.
    // Measured (this build, these seeds): worst band 4.2 % (16.5–17.5 Hz), RMS over the 20
    // bands 1.9 % (as predicted), whole band −0.33 %.
    let n = 8192;
    let dt = 0.005;
    let cp = CloughPenzien::FIRM_SOIL;
    let hann: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos())
        .collect();
    let sw2: f64 = hann.iter().map(|w| w * w).sum();
    let kmax = (20.5 * n as f64 * dt) as usize + 1;
    let mut mean = vec![0.0; kmax];
    let realisations = 128;
    for seed in 1000..1000 + realisations {
        let s = Synthetic {
            seed,
            ..Synthetic::new(seed, 1.0, (n - 1) as f64 * dt).unwrap()
        };
        let y = s.stationary().unwrap();
        assert_eq!(y.len(), n);
        let mut re: Vec<f64> = y.iter().zip(&hann).map(|(v, w)| v * w).collect();
        let mut im = vec![0.0; n];
        fft(&mut re, &mut im);
        for k in 0..kmax {
            mean[k] += dt * (re[k] * re[k] + im[k] * im[k]) / (2.0 * PI * sw2) / realisations as f64;
        }
    }
    let df = 1.0 / (n as f64 * dt);
    let ratio = |lo: f64, hi: f64| {
        let ks: Vec<usize> = (0..kmax)
            .filter(|&k| k as f64 * df >= lo && (k as f64 * df) < hi)
            .collect();
        ks.iter()
            .map(|&k| mean[k] / cp.psd(2.0 * PI * k as f64 * df, 1.0))
            .sum::<f64>()
            / ks.len() as f64
    };
    let mut worst = 0.0_f64;
    let mut report = String::new();
    for b in 0..20 {
        let lo = 0.5 + b as f64;
        let r = ratio(lo, lo + 1.0);
        report += &format!("[{lo:.1}, {:.1}) Hz: {r:.4}\n", lo + 1.0);
        worst = worst.max((r - 1.0).abs());
    }
    let all = ratio(0.5, 20.5);
    println!("{report}whole band: {all:.4}; worst band deviation {worst:.4}");
    assert!(worst < 0.08, "{report}");
    assert!((all - 1.0).abs() < 0.02, "whole band: {all}");
}

// ---------------------------------------------------------------------------------------
// The scaled motion.

#[test]
fn generate_has_the_target_pga_duration_and_time_step() {
    for envelope in [Envelope::saragoni_hart(20.0), Envelope::jennings(20.0)] {
        let s = Synthetic {
            envelope,
            ..Synthetic::new(7, 3.5, 20.0).unwrap()
        };
        let r = s.generate().unwrap();
        // The PGA is the target to rounding: one division and one product (1e-12 relative).
        assert!((r.pga() - 3.5).abs() <= 1e-12 * 3.5);
        let peak = r.samples().fold(0.0_f64, |m, v| m.max(v.abs()));
        assert!((peak - 3.5).abs() <= 1e-12 * 3.5);
        // 20 s at 0.005 s: 4000 steps, 4001 samples, ending at 20 s (to rounding of 4000·dt).
        assert_eq!(r.npts(), 4001);
        assert_eq!(s.npts(), 4001);
        assert_eq!(r.dt(), 0.005);
        assert!((r.end_time() - 20.0).abs() <= 1e-12 * 20.0);
        // Starts at rest: e(0) = 0 exactly.
        assert_eq!(r.accel(0.0), 0.0);
        // The motion is k·e(t_i)·y(t_i): dividing by the envelope gives the stationary series
        // times one constant (1e-12 relative: a few roundings per sample).
        let y = s.stationary().unwrap();
        let a: Vec<f64> = r.samples().collect();
        let ymax = y.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let eymax = y.iter().enumerate().fold(0.0_f64, |m, (i, v)| {
            m.max((s.envelope.value(i as f64 * 0.005) * v).abs())
        });
        let k = 3.5 / eymax;
        for (i, (ai, yi)) in a.iter().zip(&y).enumerate() {
            let expect = k * s.envelope.value(i as f64 * 0.005) * yi;
            assert!((ai - expect).abs() <= 1e-12 * 3.5, "sample {i}");
        }
        // Ends near zero per the envelope: e(20 s) = 0.05 for both defaults, so the last
        // sample is at most 0.05·k·max|y|.
        assert!((s.envelope.value(20.0) - 0.05).abs() < 1e-14);
        assert!(a[4000].abs() <= 0.05 * k * ymax * (1.0 + 1e-12));
    }
}

#[test]
fn the_last_second_is_weak() {
    // Over the last second e ≤ 0.064 (Saragoni-Hart) and ≤ 0.068 (Jennings) for T = 20 s,
    // and a Gaussian series' peak over 1 s is about that over the strong phase, so the last
    // second's peak is ≈ 0.07 PGA; 0.2 PGA leaves a factor 3 for the scatter of the ratio of
    // two extremes (checked on 20 fixed seeds per envelope).
    for seed in 1..=20 {
        for envelope in [Envelope::saragoni_hart(20.0), Envelope::jennings(20.0)] {
            let s = Synthetic {
                envelope,
                ..Synthetic::new(seed, 1.0, 20.0).unwrap()
            };
            let r = s.generate().unwrap();
            let tail = r.samples().skip(3800).fold(0.0_f64, |m, v| m.max(v.abs()));
            assert!(tail < 0.2, "seed {seed}, {envelope:?}: {tail}");
        }
    }
}

#[test]
fn durations_that_are_not_multiples_of_dt_are_covered() {
    let s = Synthetic::new(3, 1.0, 10.001).unwrap();
    let r = s.generate().unwrap();
    assert_eq!(r.npts(), 2002);
    assert!(r.end_time() >= 10.001);
}

// ---------------------------------------------------------------------------------------
// Validation.

fn param(e: ModelError) -> &'static str {
    match e {
        ModelError::OutOfRange { parameter, .. } => parameter.name,
        other => panic!("expected OutOfRange, got {other}"),
    }
}

/// A valid synthetic motion, from which each test below changes one parameter.
fn valid() -> Synthetic {
    Synthetic::new(1, 1.0, 20.0).unwrap()
}

#[test]
fn bad_pga_duration_and_dt_are_rejected_with_their_names_and_units() {
    let ok = valid();
    for pga in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = Synthetic::new(1, pga, 20.0).unwrap_err();
        assert!(e.to_string().contains("[m/s^2]"), "{e}");
        assert_eq!(param(e), "pga");
    }
    for d in [0.0, -5.0, 0.001, f64::NAN, f64::INFINITY] {
        assert_eq!(param(Synthetic::new(1, 1.0, d).unwrap_err()), "duration");
    }
    for dt in [0.0, -0.01, f64::NAN] {
        assert_eq!(param(Synthetic { dt, ..ok }.validate().unwrap_err()), "dt");
    }
    // ω_g·Δt ≤ π/4: 15 rad/s allows Δt up to 0.0524 s.
    assert!(Synthetic { dt: 0.05, ..ok }.validate().is_ok());
    let e = Synthetic { dt: 0.06, ..ok }.generate().unwrap_err();
    assert!(e.to_string().contains("omega_g * dt <= pi/4"), "{e}");
    assert_eq!(param(e), "dt");
}

#[test]
fn bad_filter_parameters_are_rejected_with_their_names() {
    let ok = valid();
    let filters = [
        (
            "omega_g",
            CloughPenzien {
                omega_g: 0.0,
                ..ok.filter
            },
        ),
        (
            "omega_g",
            CloughPenzien {
                omega_g: f64::NAN,
                ..ok.filter
            },
        ),
        (
            "zeta_g",
            CloughPenzien {
                zeta_g: 0.0,
                ..ok.filter
            },
        ),
        (
            "zeta_g",
            CloughPenzien {
                zeta_g: 10.5,
                ..ok.filter
            },
        ),
        (
            "omega_f",
            CloughPenzien {
                omega_f: -1.5,
                ..ok.filter
            },
        ),
        (
            "zeta_f",
            CloughPenzien {
                zeta_f: 0.005,
                ..ok.filter
            },
        ),
        (
            "zeta_f",
            CloughPenzien {
                zeta_f: f64::INFINITY,
                ..ok.filter
            },
        ),
    ];
    for (name, filter) in filters {
        let e = filter.validate().unwrap_err();
        assert!(e.to_string().contains('['), "{e}");
        assert_eq!(param(e), name);
        assert_eq!(param(Synthetic { filter, ..ok }.stationary().unwrap_err()), name);
    }
    // ω_f above a quarter of Nyquist.
    let high = CloughPenzien {
        omega_f: 200.0,
        ..ok.filter
    };
    assert!(Synthetic { filter: high, ..ok }
        .validate()
        .unwrap_err()
        .to_string()
        .contains("omega_f"));
}

#[test]
fn bad_envelope_parameters_are_rejected_with_their_names() {
    let ok = valid();
    let envelopes = [
        (
            "epsilon",
            Envelope::SaragoniHart {
                epsilon: 0.0,
                eta: 0.05,
                t_eta: 20.0,
            },
        ),
        (
            "epsilon",
            Envelope::SaragoniHart {
                epsilon: 1.0,
                eta: 0.05,
                t_eta: 20.0,
            },
        ),
        (
            "eta",
            Envelope::SaragoniHart {
                epsilon: 0.2,
                eta: 1.5,
                t_eta: 20.0,
            },
        ),
        (
            "t_eta",
            Envelope::SaragoniHart {
                epsilon: 0.2,
                eta: 0.05,
                t_eta: 0.0,
            },
        ),
        (
            "t1",
            Envelope::Jennings {
                t1: 0.0,
                t2: 10.0,
                alpha: 0.3,
            },
        ),
        (
            "t2",
            Envelope::Jennings {
                t1: 3.0,
                t2: 2.0,
                alpha: 0.3,
            },
        ),
        (
            "alpha",
            Envelope::Jennings {
                t1: 3.0,
                t2: 10.0,
                alpha: -0.3,
            },
        ),
    ];
    for (name, envelope) in envelopes {
        assert_eq!(param(envelope.validate().unwrap_err()), name);
        assert_eq!(param(Synthetic { envelope, ..ok }.generate().unwrap_err()), name);
    }
}

#[test]
fn too_many_steps_are_rejected() {
    let ok = valid();
    // Too many steps: a huge duration, or a filter so lightly damped and slow that the
    // warm-up alone exceeds the limit.
    let long = Synthetic::new(1, 1.0, 1e7).unwrap_err();
    assert!(
        matches!(long, ModelError::Inconsistent { input: "synthetic", .. }),
        "{long}"
    );
    let slow = CloughPenzien {
        omega_f: 1e-3,
        zeta_f: 0.01,
        ..ok.filter
    };
    let e = Synthetic { filter: slow, ..ok }.validate().unwrap_err();
    assert!(e.to_string().contains(&MAX_STEPS.to_string()), "{e}");
}

#[test]
fn psd_is_even_zero_at_rest_and_tends_to_the_kanai_tajimi_tail() {
    let cp = CloughPenzien::default();
    assert_eq!(cp, CloughPenzien::FIRM_SOIL);
    assert_eq!(cp.psd(0.0, 1.0), 0.0);
    assert_eq!(cp.psd(7.0, 2.0), cp.psd(-7.0, 2.0));
    assert!((cp.psd(7.0, 2.0) - 2.0 * cp.psd(7.0, 1.0)).abs() < 1e-15);
    // At ω = ω_g the Kanai-Tajimi factor is (1 + 4ζ²)/(4ζ²) (Clough & Penzien's form).
    let kt = (1.0 + 4.0 * 0.36) / (4.0 * 0.36);
    let w: f64 = 15.0;
    let hp = w.powi(4) / ((2.25 - 225.0_f64).powi(2) + 4.0 * 0.36 * 2.25 * 225.0);
    assert!((cp.psd(15.0, 1.0) - kt * hp).abs() < 1e-14);
    // Far above ω_g: S → S0 · 4ζg²ωg²/ω² (1e-3 relative at 1e4 rad/s).
    let w = 1e4;
    assert!((cp.psd(w, 1.0) / (4.0 * 0.36 * 225.0 / (w * w)) - 1.0).abs() < 1e-3);
}
