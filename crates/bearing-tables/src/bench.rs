//! `bearing-tables bench`: timings that the performance targets are judged by, printed as a
//! table (a benchmark that reports numbers, not a timed test).

use bearing_geometry::{
    GridSpec, JournalBearing, Model, NewtonOptions, Pivot, TiltingPadBearing, TiltingPadModel,
};
use reynolds_core::grid::Grid;
use reynolds_core::{Cavitation, Reynolds};
use std::time::Instant;

/// The benchmark bearing: Lund & Thomsen's two-axial-groove bearing, L/D = 0.5.
fn bearing() -> anyhow::Result<JournalBearing> {
    Ok(JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5)?)
}

fn time_per<F: FnMut() -> anyhow::Result<()>>(reps: usize, mut f: F) -> anyhow::Result<f64> {
    f()?; // warm up
    let t = Instant::now();
    for _ in 0..reps {
        f()?;
    }
    Ok(t.elapsed().as_secs_f64() / reps as f64)
}

/// Most repetitions of each timing (the fastest is repeated 20 times as often).
pub const MAX_REPS: usize = 1000;

/// Refuse a grid whose benchmark would need more memory than the limit: the model's two
/// lands and the lone land timed beside them, factorized on up to two threads.
fn check_memory(nt: usize, nz: usize) -> anyhow::Result<()> {
    let nodes = nt as u128 * nz as u128;
    let bytes = tablegen::limits::film_bytes(3 * nodes, 2 * nodes, 2);
    tablegen::limits::check(
        format!(
            "bench --circumferential {nt} --axial {nz} (3 lands of {nt} x {nz} nodes, 2 threads)"
        ),
        bytes,
    )?;
    Ok(())
}

/// Run the benchmark at `nt` x `nz` nodes per land with `reps` repetitions.
pub fn run(nt: usize, nz: usize, reps: usize) -> anyhow::Result<()> {
    if reps > MAX_REPS {
        anyhow::bail!("--reps {reps}: at most {MAX_REPS} repetitions");
    }
    check_memory(nt, nz)?;
    let b = bearing()?;
    let grid = GridSpec::uniform(nt, nz);
    let model = Model::new(&b, &grid, Cavitation::SwiftStieber)?;
    let opts = NewtonOptions::default();
    println!("bearing: two-axial-groove (Lund & Thomsen), L/D = 0.5, Swift-Stieber, {nt} x {nz} nodes per land (2 lands), {reps} repetitions");

    let land = Grid::uniform_pad(100f64.to_radians(), 260f64.to_radians(), nt, nz)?;
    let solver = Reynolds::new(land, 4.0)?;
    let h = solver.grid().sample(&|t, _| 1.0 - 0.5 * t.cos());
    let t_fact = time_per(reps * 20, || Ok(solver.factorize_film(&h)?))?;
    println!(
        "{:<58} {:>10.4} ms",
        "one factorization of one land (assembly included)",
        1e3 * t_fact
    );

    let eps: Vec<f64> = (0..8).map(|k| 0.1 + 0.1 * k as f64).collect();
    let mut fact = 0;
    let t_ecc = time_per(reps, || {
        for &e in &eps {
            fact = model.at_eccentricity(e, &opts)?.factorizations;
        }
        Ok(())
    })? / eps.len() as f64;
    println!(
        "{:<58} {:>10.4} ms",
        "equilibrium point, prescribed eccentricity (mean of 8)",
        1e3 * t_ecc
    );

    let som: Vec<f64> = (0..8).map(|k| 5.0 * 0.5f64.powi(k)).collect();
    let mut facts = Vec::new();
    let t_som = time_per(reps, || {
        facts.clear();
        for &s in &som {
            facts.push(model.at_sommerfeld(s, &opts)?.factorizations);
        }
        Ok(())
    })? / som.len() as f64;
    let mean_fact = facts.iter().sum::<usize>() as f64 / facts.len() as f64;
    println!(
        "{:<58} {:>10.4} ms",
        "equilibrium point, prescribed Sommerfeld (mean of 8)",
        1e3 * t_som
    );
    println!(
        "{:<58} {:>10.1}   (land factorizations; {:.1} per land; last eccentricity point: {})",
        "  factorizations per Sommerfeld point",
        mean_fact,
        mean_fact / 2.0,
        fact
    );

    let text = format!(
        "[bearing]\ntype = \"plain\"\nlength-to-diameter = 0.5\ngrooves = {{ count = 2, width-deg = 20.0, first-center-deg = 90.0 }}\n[sweep]\nsommerfeld = [{}]\n[solver]\ngrid = {{ circumferential = {nt}, axial = {nz} }}\n[output]\nname = \"bench\"\n",
        (0..40)
            .map(|k| format!("{}", 0.02 * (250f64).powf(k as f64 / 39.0)))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let plan = tablegen::parse(&text)?;
    let mut rates = Vec::new();
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()?;
        let secs = time_per(reps.max(1), || {
            pool.install(|| tablegen::run(&plan, &|| {}))?;
            Ok(())
        })?;
        rates.push(40.0 / secs);
        println!(
            "{:<58} {:>10.1} points/s ({:.3} s per sweep)",
            format!(
                "40-point Sommerfeld sweep, {}",
                crate::count(threads, "thread", "threads")
            ),
            40.0 / secs,
            secs
        );
    }
    println!(
        "{:<58} {:>10.2} x",
        "speed-up, 2 threads over 1",
        rates[1] / rates[0]
    );
    tilting_pad(reps)?;
    active(reps)
}

/// Five-pad tilting-pad bearing (load between pads, 60-degree centrally pivoted pads,
/// preload 0.25, L/D = 0.5, rigid pivots) at 30 x 30 nodes per pad: time per equilibrium
/// point and per extra excitation frequency (the pad reduction alone).
fn tilting_pad(reps: usize) -> anyhow::Result<()> {
    let b = TiltingPadBearing::equal_pads(0.5, 5, 60.0, 0.5, 0.25, 36.0, Pivot::Rigid, 0.0, 0.0)?;
    let model = TiltingPadModel::new(
        &b,
        &GridSpec::uniform(30, 30),
        reynolds_core::Cavitation::SwiftStieber,
    )?;
    let opts = NewtonOptions {
        tolerance: 1e-7,
        max_iterations: 100,
        ..NewtonOptions::default()
    };
    println!();
    println!("bearing: 5-pad tilting-pad, LBP, 60 deg pads, preload 0.25, L/D = 0.5, Swift-Stieber, 30 x 30 nodes per pad");
    let som = [2.0, 1.0, 0.5, 0.2];
    let mut facts = Vec::new();
    let mut last = None;
    let t_point = time_per(reps, || {
        facts.clear();
        for &s in &som {
            let sol = model.at_sommerfeld(s, &opts)?;
            facts.push(sol.factorizations);
            last = Some(sol);
        }
        Ok(())
    })? / som.len() as f64;
    println!(
        "{:<58} {:>10.4} ms",
        "equilibrium point, prescribed Sommerfeld (mean of 4)",
        1e3 * t_point
    );
    println!(
        "{:<58} {:>10.1}   (pad factorizations)",
        "  factorizations per point",
        facts.iter().sum::<usize>() as f64 / facts.len() as f64
    );
    let sol = last.ok_or_else(|| anyhow::anyhow!("no tilting-pad solution"))?;
    let n = 20_000;
    let t = Instant::now();
    let mut acc = 0.0;
    for k in 0..n {
        acc += sol.reduced(0.5 + k as f64 * 1e-4).k[0][0];
    }
    let per = t.elapsed().as_secs_f64() / n as f64;
    println!(
        "{:<58} {:>10.5} ms   (checksum {acc:.3e})",
        "per extra excitation frequency (pad reduction)",
        1e3 * per
    );
    Ok(())
}

/// The actively lubricated example bearing (configs/active_tpjb_4pad_lbp.toml, its grid):
/// a table of 20 Sommerfeld numbers x 30 frequencies x 21 x 21 gains (one supply pressure),
/// split into the equilibrium points and the gain/frequency algebra.
fn active(reps: usize) -> anyhow::Result<()> {
    use bearing_geometry::active::{ActiveDynamics, Gains};
    let text = include_str!("../../../configs/active_tpjb_4pad_lbp.toml");
    let mut plan = tablegen::parse(text)?;
    let som: Vec<f64> = (0..20).map(|k| 3.0 * 0.8f64.powi(k)).collect();
    plan.points = tablegen::config::PointAxis::Sommerfeld(som.clone());
    plan.frequency =
        tablegen::config::FrequencyAxis::Ratio((1..=30).map(|k| 0.25 * k as f64).collect());
    plan.gains.gain_p = (0..21).map(|k| -2.0e4 + 2.0e3 * k as f64).collect();
    plan.gains.gain_d = (0..21).map(|k| -40.0 + 4.0 * k as f64).collect();
    let Some(tp) = tablegen::family::tilting::TiltingPad::of(plan.family.as_ref()) else {
        anyhow::bail!("the active example is a tilting-pad bearing");
    };
    let mut tp = tp.clone();
    tp.supply_pressure_pa.truncate(1);
    plan.family = std::sync::Arc::new(tp.clone());
    let (bearing, supply_pressure_pa) = (&tp.bearing, &tp.supply_pressure_pa);
    let model = TiltingPadModel::new(bearing, &plan.grid, plan.cavitation)?
        .with_supply_pressure(supply_pressure_pa[0])?;
    println!();
    println!(
        "bearing: configs/active_tpjb_4pad_lbp.toml (4 pads LBP, orifice mid-pad, 2 valves), {} x {} nodes per pad before refinement; table of 20 S x 30 frequencies x 21 x 21 gains, supply {} Pa",
        plan.grid.circumferential, plan.grid.axial, supply_pressure_pa[0]
    );
    let t = Instant::now();
    let mut sols = Vec::new();
    for &s in &som {
        sols.push(model.at_sommerfeld(s, &plan.newton)?);
    }
    let t_eq = t.elapsed().as_secs_f64();
    let facts: usize = sols.iter().map(|s| s.factorizations).sum();
    println!(
        "{:<58} {:>10.4} ms   ({:.0} pad factorizations per point)",
        "equilibrium point (mean of 20, one thread)",
        1e3 * t_eq / 20.0,
        facts as f64 / 20.0
    );
    let lub = bearing.active.as_ref().expect("active");
    let ph = bearing.physical.as_ref().expect("physical");
    let gains: Vec<Gains> = plan
        .gains
        .gain_p
        .iter()
        .flat_map(|&p| {
            plan.gains.gain_d.iter().map(move |&d| Gains {
                p_v_per_m: p,
                d_v_s_per_m: d,
            })
        })
        .collect();
    let before = reynolds_core::factorizations_on_this_thread();
    let mut acc = 0.0;
    let (mut t_freq, mut t_gain) = (0.0, 0.0);
    for _ in 0..reps {
        for sol in &sols {
            let dynm = ActiveDynamics::new(sol, lub, ph)?;
            let t = Instant::now();
            let terms = plan
                .frequency
                .values()
                .iter()
                .map(|&f| dynm.at_frequency(f))
                .collect::<Result<Vec<_>, _>>()?;
            t_freq += t.elapsed().as_secs_f64();
            let t = Instant::now();
            for term in &terms {
                for &g in &gains {
                    let (r, sat) = term.coefficients(g);
                    acc += r.k[0][0] + r.b[1][1] + f64::from(u8::from(sat));
                }
            }
            t_gain += t.elapsed().as_secs_f64();
        }
    }
    let (t_freq, t_gain) = (t_freq / reps as f64, t_gain / reps as f64);
    let n_points = (som.len() * plan.frequency.values().len() * gains.len()) as f64;
    println!(
        "{:<58} {:>10.4} ms   (Z_0 and R_v, per equilibrium point)",
        "30 frequencies: lumped port and pad algebra",
        1e3 * t_freq / 20.0
    );
    println!(
        "{:<58} {:>10.4} s    (checksum {acc:.3e})",
        "264600 gain-frequency points: coefficients", t_gain
    );
    println!(
        "{:<58} {:>10.3e} points/s ({:.1e} with the frequency algebra)",
        "gain-frequency points per second, one core",
        n_points / t_gain,
        n_points / (t_gain + t_freq)
    );
    println!(
        "{:<58} {:>10}",
        "factorizations for the gain and frequency axes",
        reynolds_core::factorizations_on_this_thread() - before
    );
    // The whole sweep (stability per gain point included), both threads, table in memory.
    let t = Instant::now();
    let res = tablegen::run(&plan, &|| {})?;
    println!(
        "{:<58} {:>10.3} s    ({}, {}; equilibrium, algebra, wfr/mcrit per gain point, table)",
        "whole sweep in memory, all threads",
        t.elapsed().as_secs_f64(),
        crate::count(res.table.len(), "row", "rows"),
        crate::count(
            res.failures.values().sum::<usize>(),
            "failed point",
            "failed points"
        )
    );
    Ok(())
}
