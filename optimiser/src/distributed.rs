//! Distributed evaluation over MPI (cargo feature `mpi`, rsmpi against MPICH): rank 0 runs
//! the algorithm and writes all output; every other rank loads the FMU and evaluates the
//! designs it is sent on its own thread pool. Designs are handed out one at a time as
//! results come back, so ranks of different speed stay busy; results are put back in design
//! order and finished (normalised) on rank 0, so they equal a single-process run bit for bit.
//! Without the feature, `Cluster` cannot be constructed and `--mpi` is refused.

use crate::problem::Problem;
use crate::run::Evaluate;
use anyhow::Result;

#[cfg(feature = "mpi")]
mod imp {
    use super::*;
    use crate::problem::Evaluation;
    use mpi::environment::Universe;
    use mpi::point_to_point::{Destination, Source, Status};
    use mpi::topology::{Communicator, SimpleCommunicator};
    use mpi::Threading;
    use std::sync::mpsc;
    use std::sync::{Arc, Mutex};
    use std::time::Duration;

    const TAG_HELLO: i32 = 1;
    const TAG_DESIGN: i32 = 2;
    const TAG_RESULT: i32 = 3;
    const TAG_STOP: i32 = 4;

    /// An MPI job: this process's place in it.
    pub struct Cluster {
        _universe: Universe,
        world: SimpleCommunicator,
    }

    fn encode(index: u64, raw: &Result<Vec<f64>, String>) -> Vec<u8> {
        let mut b = index.to_le_bytes().to_vec();
        match raw {
            Ok(v) => {
                b.push(1);
                v.iter()
                    .for_each(|x| b.extend_from_slice(&x.to_bits().to_le_bytes()));
            }
            Err(m) => {
                b.push(0);
                b.extend_from_slice(m.as_bytes());
            }
        }
        b
    }

    fn decode(b: &[u8]) -> (usize, Result<Vec<f64>, String>) {
        let index = u64::from_le_bytes(b[..8].try_into().expect("8 bytes")) as usize;
        let body = &b[9..];
        if b[8] == 1 {
            (
                index,
                Ok(body
                    .chunks_exact(8)
                    .map(|c| f64::from_bits(u64::from_le_bytes(c.try_into().expect("8 bytes"))))
                    .collect()),
            )
        } else {
            (index, Err(String::from_utf8_lossy(body).into_owned()))
        }
    }

    impl Cluster {
        pub fn init() -> Result<Cluster> {
            // Only the main thread talks MPI; worker threads hand results to it.
            let (universe, _) = mpi::initialize_with_threading(Threading::Funneled)
                .ok_or_else(|| anyhow::anyhow!("MPI is already initialised"))?;
            let world = universe.world();
            Ok(Cluster {
                _universe: universe,
                world,
            })
        }

        pub fn rank(&self) -> i32 {
            self.world.rank()
        }

        pub fn size(&self) -> i32 {
            self.world.size()
        }

        /// Ends the whole job (all ranks) with `code`.
        pub fn abort(&self, code: i32) -> ! {
            self.world.abort(code)
        }

        /// Rank 0's evaluator: learns each worker's thread count, then hands out designs.
        pub fn evaluator<'a, R: Problem>(&'a self, source: &'a R) -> Box<dyn Evaluate + 'a> {
            let mut slots = vec![0usize; self.size() as usize];
            for _ in 1..self.size() {
                let (msg, status): (Vec<u64>, Status) =
                    self.world.any_process().receive_vec_with_tag(TAG_HELLO);
                slots[status.source_rank() as usize] =
                    msg.first().copied().unwrap_or(1).max(1) as usize;
            }
            Box::new(MpiEvaluator {
                cluster: self,
                source,
                slots,
            })
        }

        /// A worker rank: evaluates what rank 0 sends until it says stop.
        pub fn serve<R: Problem>(&self, source: &R, threads: usize) -> Result<()> {
            let root = self.world.process_at_rank(0);
            // Two designs per thread in flight, so no thread waits for the next one to arrive.
            root.send_with_tag(&[2 * threads.max(1) as u64][..], TAG_HELLO);
            let (job_tx, job_rx) = mpsc::channel::<(u64, usize, Vec<f64>)>();
            let job_rx = Arc::new(Mutex::new(job_rx));
            let (res_tx, res_rx) = mpsc::channel::<(u64, Result<Vec<f64>, String>)>();
            std::thread::scope(|s| -> Result<()> {
                for _ in 0..threads.max(1) {
                    let (job_rx, res_tx) = (job_rx.clone(), res_tx.clone());
                    let mut worker = source.make_worker()?;
                    s.spawn(move || loop {
                        let job = job_rx.lock().expect("job queue").recv();
                        let Ok((index, part, x)) = job else { break };
                        let raw = source.evaluate_part(&mut worker, &x, part);
                        if res_tx.send((index, raw)).is_err() {
                            break;
                        }
                    });
                }
                drop(res_tx);
                loop {
                    while let Ok((index, raw)) = res_rx.try_recv() {
                        root.send_with_tag(&encode(index, &raw)[..], TAG_RESULT);
                    }
                    match root.immediate_probe() {
                        Some(status) if status.tag() == TAG_STOP => {
                            let _: (Vec<u8>, Status) = root.receive_vec_with_tag(TAG_STOP);
                            break;
                        }
                        Some(_) => {
                            let (msg, _): (Vec<f64>, Status) =
                                root.receive_vec_with_tag(TAG_DESIGN);
                            let _ =
                                job_tx.send((msg[0] as u64, msg[1] as usize, msg[2..].to_vec()));
                        }
                        None => std::thread::sleep(Duration::from_micros(200)),
                    }
                }
                drop(job_tx);
                Ok(())
            })
        }

        /// Tells every worker rank to stop.
        pub fn stop_workers(&self) {
            for r in 1..self.size() {
                self.world
                    .process_at_rank(r)
                    .send_with_tag(&[0u8][..], TAG_STOP);
            }
        }
    }

    struct MpiEvaluator<'a, R: Problem> {
        cluster: &'a Cluster,
        source: &'a R,
        slots: Vec<usize>,
    }

    impl<R: Problem> Evaluate for MpiEvaluator<'_, R> {
        fn parallelism(&self) -> usize {
            self.slots.iter().skip(1).sum::<usize>().max(1)
        }

        fn evaluate(&mut self, designs: &[Vec<f64>]) -> Vec<Evaluation> {
            let world = &self.cluster.world;
            // The jobs are (design, part) pairs: job i is part i % parts of design i / parts.
            let parts = self.source.parts().max(1);
            let jobs = designs.len() * parts;
            let send = |rank: i32, i: usize| {
                let x = &designs[i / parts];
                let mut msg = Vec::with_capacity(x.len() + 2);
                msg.push(i as f64);
                msg.push((i % parts) as f64);
                msg.extend_from_slice(x);
                world
                    .process_at_rank(rank)
                    .send_with_tag(&msg[..], TAG_DESIGN);
            };
            let mut results: Vec<Option<Result<Vec<f64>, String>>> = vec![None; jobs];
            let (mut next, mut outstanding) = (0, 0);
            for (rank, &n) in self.slots.iter().enumerate().skip(1) {
                for _ in 0..n {
                    if next < jobs {
                        send(rank as i32, next);
                        next += 1;
                        outstanding += 1;
                    }
                }
            }
            while outstanding > 0 {
                // Probe and sleep rather than block: MPICH's blocking receive spins, which
                // would take a core away from the evaluations.
                let source = loop {
                    match world.any_process().immediate_probe_with_tag(TAG_RESULT) {
                        Some(st) => break st.source_rank(),
                        None => std::thread::sleep(Duration::from_micros(100)),
                    }
                };
                let (msg, status): (Vec<u8>, Status) = world
                    .process_at_rank(source)
                    .receive_vec_with_tag(TAG_RESULT);
                let (i, raw) = decode(&msg);
                results[i] = Some(raw);
                outstanding -= 1;
                if next < jobs {
                    send(status.source_rank(), next);
                    next += 1;
                    outstanding += 1;
                }
            }
            let mut raw = results.into_iter().map(|r| r.expect("every job answered"));
            (0..designs.len())
                .map(|_| self.source.combine(raw.by_ref().take(parts).collect()))
                .collect()
        }
    }
}

#[cfg(not(feature = "mpi"))]
mod imp {
    use super::*;

    /// Stands in for the MPI job when the `mpi` feature is off: it cannot be constructed.
    pub struct Cluster {
        never: std::convert::Infallible,
    }

    impl Cluster {
        pub fn init() -> Result<Cluster> {
            anyhow::bail!("this orca-opt was built without MPI support; rebuild with `cargo build --release -p orca-opt --features mpi` (needs an MPI such as MPICH and libclang)")
        }
        pub fn rank(&self) -> i32 {
            match self.never {}
        }
        pub fn size(&self) -> i32 {
            match self.never {}
        }
        pub fn abort(&self, _code: i32) -> ! {
            match self.never {}
        }
        pub fn evaluator<'a, R: Problem>(&'a self, _source: &'a R) -> Box<dyn Evaluate + 'a> {
            match self.never {}
        }
        pub fn serve<R: Problem>(&self, _source: &R, _threads: usize) -> Result<()> {
            match self.never {}
        }
        pub fn stop_workers(&self) {
            match self.never {}
        }
    }
}

pub use imp::Cluster;
