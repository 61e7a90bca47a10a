//! `--compare-cost OTHER_DIST`: the controller's and the plant's step costs of two builds measured in one run on
//! one machine. Each build's plant and controller FMUs run their own Fig. 3 closed loop (the
//! options' start values; Gauss-Seidel order, 1 ms); the loops advance in alternating batches
//! of steps, so that the host's load falls on both alike, and the controller's part of each step
//! is timed: setting y, reading u and `fmi2DoStep` (a build with direct feedthrough computes its
//! sample when u is read, one without it in the step), and the plant's: setting u and
//! `fmi2DoStep`. Prints the median and the interquartile range of the time per step of each, and
//! the ratio of the medians, the controller's first.

use crate::fmu::Fmu;
use crate::options::Options;
use std::path::Path;
use std::time::Instant;

const BATCHES: usize = 40;
const PER_BATCH: usize = 500;

/// One closed loop of loaded FMUs at time `t`.
struct Loop {
    plant: Fmu,
    ctrl: Fmu,
    t: f64,
    vrs: [[u32; 2]; 4],
}

impl Loop {
    fn new(dist: &Path, o: &Options) -> Result<Loop, String> {
        let mut options = o.clone();
        options.dist = dist.to_path_buf();
        let (plant, ctrl) = crate::load(&options)?;
        crate::initialize(&plant, &ctrl, &options)?;
        let vrs = [
            [plant.vr("theta1")?, plant.vr("theta2")?],
            [ctrl.vr("y1")?, ctrl.vr("y2")?],
            [ctrl.vr("u1")?, ctrl.vr("u2")?],
            [plant.vr("u1")?, plant.vr("u2")?],
        ];
        Ok(Loop {
            plant,
            ctrl,
            t: 0.0,
            vrs,
        })
    }

    /// One closed-loop step; the time of the controller's calls and of the plant's (s).
    fn step(&mut self) -> Result<[f64; 2], String> {
        let (p, c) = (&self.plant, &self.ctrl);
        let (mut y, mut u) = ([0.0; 2], [0.0; 2]);
        unsafe {
            p.check(
                "fmi2GetReal",
                (p.functions.get_real)(p.component, self.vrs[0].as_ptr(), 2, y.as_mut_ptr()),
            )?;
            let start = Instant::now();
            c.check(
                "fmi2SetReal",
                (c.functions.set_real)(c.component, self.vrs[1].as_ptr(), 2, y.as_ptr()),
            )?;
            c.check(
                "fmi2GetReal",
                (c.functions.get_real)(c.component, self.vrs[2].as_ptr(), 2, u.as_mut_ptr()),
            )?;
            let status = (c.functions.do_step)(c.component, self.t, 0.001, 1);
            let controller = start.elapsed().as_secs_f64();
            c.check("fmi2DoStep", status)?;
            let start = Instant::now();
            let set = (p.functions.set_real)(p.component, self.vrs[3].as_ptr(), 2, u.as_ptr());
            let status = (p.functions.do_step)(p.component, self.t, 0.001, 1);
            let plant = start.elapsed().as_secs_f64();
            p.check("fmi2SetReal", set)?;
            p.check("fmi2DoStep", status)?;
            self.t += 0.001;
            Ok([controller, plant])
        }
    }

    /// The mean time per call (µs) of a batch: the controller's and the plant's.
    fn batch(&mut self) -> Result<[f64; 2], String> {
        let mut total = [0.0; 2];
        for _ in 0..PER_BATCH {
            let [c, p] = self.step()?;
            total[0] += c;
            total[1] += p;
        }
        Ok(total.map(|t| t / PER_BATCH as f64 * 1e6))
    }
}

fn quartiles(mut v: Vec<f64>) -> [f64; 3] {
    v.sort_by(|a, b| a.total_cmp(b));
    let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
    [q(0.25), q(0.5), q(0.75)]
}

pub fn compare(o: &Options, other: &Path) -> Result<(), String> {
    let mut this = Loop::new(&o.dist, o)?;
    let mut that = Loop::new(other, o)?;
    // Warm-up, then alternating batches; a loop that reaches the stop time starts again.
    this.batch()?;
    that.batch()?;
    // [this, that] × [controller, plant]
    let mut times: [[Vec<f64>; 2]; 2] = Default::default();
    for _ in 0..BATCHES {
        for (l, dist) in [(&mut this, o.dist.as_path()), (&mut that, other)] {
            if l.t + PER_BATCH as f64 * 0.001 > o.stop {
                *l = Loop::new(dist, o)?;
            }
        }
        for (k, l) in [&mut this, &mut that].into_iter().enumerate() {
            let [c, p] = l.batch()?;
            times[k][0].push(c);
            times[k][1].push(p);
        }
    }
    let [[ca, pa], [cb, pb]] = times;
    let heads = [
        "controller per step (set y, get u, fmi2DoStep)",
        "plant per step (set u, fmi2DoStep)",
    ];
    for (head, a, b) in [(heads[0], ca, cb), (heads[1], pa, pb)] {
        let (qa, qb) = (quartiles(a), quartiles(b));
        println!("{head}, {BATCHES} alternating batches of {PER_BATCH} closed-loop steps at 1 ms");
        for (name, q) in [(o.dist.display(), qa), (other.display(), qb)] {
            println!(
                "  {name:<40} median {:.3} us   IQR {:.3} .. {:.3}",
                q[1], q[0], q[2]
            );
        }
        println!(
            "  ratio of the medians, {} / {}: {:.3}",
            o.dist.display(),
            other.display(),
            qa[1] / qb[1]
        );
    }
    Ok(())
}
