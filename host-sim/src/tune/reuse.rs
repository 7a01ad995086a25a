//! Outcomes reused within one tuning run: [`Reuse`] wraps the cases of a [`tune`] call and keeps
//! the outcome of every run that completed, keyed by the case and the gains' bits, so a run asked
//! for again is not simulated again. The per-group searches of
//! [`Normalization::PerGroupOptimum`] start their swarms from the same seeds as the robust
//! search, so the robust swarm's first generation is exactly the groups' first generations put
//! together; the baselines and the hand-tuned candidates repeat too. A run is deterministic (the
//! same case and gains give the same outcome, bit for bit: [`Evaluate::run`]), so reusing it
//! changes no figure.
//!
//! [`tune`]: crate::tune::search::tune
//! [`Normalization::PerGroupOptimum`]: crate::tune::search::Normalization::PerGroupOptimum

use crate::experiment::{Gains, LoopModel};
use crate::tune::cutoff::CaseCutoff;
use crate::tune::objective::Outcome;
use crate::tune::search::Evaluate;
use anyhow::{anyhow, Result};
use std::collections::HashMap;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// The key of a run: its case and the bits of its gains.
type Key = (usize, [u64; 5]);

/// `inner`'s cases, with the outcomes of completed runs kept (module documentation).
pub struct Reuse<'a> {
    inner: &'a dyn Evaluate,
    kept: Mutex<HashMap<Key, Outcome>>,
    reused: AtomicUsize,
}

impl<'a> Reuse<'a> {
    /// Wraps `inner`.
    pub fn new(inner: &'a dyn Evaluate) -> Self {
        Self {
            inner,
            kept: Mutex::new(HashMap::new()),
            reused: AtomicUsize::new(0),
        }
    }

    /// Runs answered from a kept outcome so far.
    pub fn reused(&self) -> usize {
        self.reused.load(Ordering::Relaxed)
    }

    fn key(case: usize, g: &Gains) -> Key {
        (case, [g.kp, g.ki, g.kd, g.lambda, g.mu].map(f64::to_bits))
    }

    fn kept(&self, key: &Key) -> Result<Option<Outcome>> {
        let kept = self
            .kept
            .lock()
            .map_err(|_| anyhow!("the tuner's kept outcomes were poisoned by a panic"))?;
        let o = kept.get(key).copied();
        if o.is_some() {
            self.reused.fetch_add(1, Ordering::Relaxed);
        }
        Ok(o)
    }

    fn keep(&self, key: Key, o: Outcome) -> Result<Outcome> {
        self.kept
            .lock()
            .map_err(|_| anyhow!("the tuner's kept outcomes were poisoned by a panic"))?
            .insert(key, o);
        Ok(o)
    }
}

impl Evaluate for Reuse<'_> {
    fn cases(&self) -> usize {
        self.inner.cases()
    }
    fn case_name(&self, case: usize) -> String {
        self.inner.case_name(case)
    }
    fn loop_model(&self, case: usize) -> LoopModel {
        self.inner.loop_model(case)
    }
    fn stiffness(&self, case: usize) -> f64 {
        self.inner.stiffness(case)
    }
    fn baseline(&self, case: usize) -> Gains {
        self.inner.baseline(case)
    }
    fn group(&self, case: usize) -> usize {
        self.inner.group(case)
    }
    fn run(&self, case: usize, gains: &Gains) -> Result<Outcome> {
        let key = Self::key(case, gains);
        match self.kept(&key)? {
            Some(o) => Ok(o),
            None => self.keep(key, self.inner.run(case, gains)?),
        }
    }
    fn run_cut(
        &self,
        case: usize,
        gains: &Gains,
        cutoff: &CaseCutoff<'_>,
    ) -> Result<Option<Outcome>> {
        let key = Self::key(case, gains);
        if let Some(o) = self.kept(&key)? {
            return Ok(Some(o));
        }
        match self.inner.run_cut(case, gains, cutoff)? {
            Some(o) => self.keep(key, o).map(Some),
            None => Ok(None),
        }
    }
    fn lanes(&self) -> usize {
        self.inner.lanes()
    }
    /// The kept outcomes answered here, the other runs handed on together.
    fn run_cut_each(
        &self,
        cases: &[usize],
        gains: &Gains,
        cutoffs: &[CaseCutoff<'_>],
    ) -> Vec<Result<Option<Outcome>>> {
        let keys: Vec<Key> = cases.iter().map(|&c| Self::key(c, gains)).collect();
        let kept: Vec<Result<Option<Outcome>>> = keys.iter().map(|k| self.kept(k)).collect();
        let (todo, todo_cutoffs): (Vec<usize>, Vec<CaseCutoff<'_>>) = kept
            .iter()
            .zip(cases.iter().zip(cutoffs))
            .filter(|(k, _)| matches!(k, Ok(None)))
            .map(|(_, (&c, cutoff))| (c, *cutoff))
            .unzip();
        let mut fresh = self
            .inner
            .run_cut_each(&todo, gains, &todo_cutoffs)
            .into_iter();
        kept.into_iter()
            .zip(keys)
            .map(|(kept, key)| match kept? {
                Some(o) => Ok(Some(o)),
                None => match fresh.next() {
                    Some(Ok(Some(o))) => self.keep(key, o).map(Some),
                    Some(other) => other,
                    None => Err(anyhow!(
                        "the simulator answered fewer runs than it was given"
                    )),
                },
            })
            .collect()
    }
}
