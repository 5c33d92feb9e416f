//! The order of a communication point: a graph over variables whose edges are
//! the connections (output → input) and each FMU's direct feedthrough
//! (input → output, from `<ModelStructure><Outputs>`), sorted topologically.
//!
//! Gauss-Seidel: at each communication point the master walks that order,
//! setting each input from its source and refreshing each output that depends
//! on a driven input, so a value produced at t reaches its consumers at t
//! through declared feedthrough, and one step later otherwise. Jacobi: inputs
//! are set from the values of the end of the previous step, refreshing
//! nothing, so every connection lags one step. A cycle in the graph is an
//! algebraic loop: Gauss-Seidel refuses it, naming the cycle.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use armc_fmi2_xml::VarType;
use armc_fmi2_xml::model_description::ScalarVariable;

use crate::component::Component;
use crate::error::MasterError;
use crate::ssp::ConnectionSpec;

/// The coupling scheme.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Sequential, in feedthrough order (default).
    GaussSeidel,
    /// All inputs from the previous step's outputs.
    Jacobi,
}

impl Mode {
    /// The name used in summaries and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Mode::GaussSeidel => "gauss-seidel",
            Mode::Jacobi => "jacobi",
        }
    }
}

/// Where a driven input's value comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// An output signal (index into [`Plan::outputs`]).
    Output(usize),
    /// A file signal (index into the run's file inputs).
    File(usize),
}

/// An output of a component: a signal of the system.
#[derive(Clone, Debug)]
pub struct OutputSignal {
    /// Component index.
    pub comp: usize,
    /// The variable.
    pub var: ScalarVariable,
    /// `component.variable`
    pub name: String,
    /// Depends on a driven input of its component (refreshed in Gauss-Seidel).
    pub feedthrough: bool,
}

/// A driven input.
#[derive(Clone, Debug)]
pub struct InputSignal {
    /// Component index.
    pub comp: usize,
    /// The variable.
    pub var: ScalarVariable,
    /// `component.variable`
    pub name: String,
    /// What drives it.
    pub source: Source,
}

/// One batched FMI operation of a communication point.
#[derive(Clone, Debug, PartialEq)]
pub enum Op {
    /// Set inputs of one component and type from their sources.
    Set {
        /// Component index.
        comp: usize,
        /// FMI type.
        ty: VarType,
        /// Value references.
        vrs: Vec<u32>,
        /// Their sources.
        sources: Vec<Source>,
    },
    /// Get outputs of one component and type into their signal slots.
    Get {
        /// Component index.
        comp: usize,
        /// FMI type.
        ty: VarType,
        /// Value references.
        vrs: Vec<u32>,
        /// Indices into [`Plan::outputs`].
        slots: Vec<usize>,
    },
}

impl Op {
    /// The component the operation calls.
    pub fn comp(&self) -> usize {
        match self {
            Op::Set { comp, .. } | Op::Get { comp, .. } => *comp,
        }
    }
}

/// The plan of a system.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Every output of every component.
    pub outputs: Vec<OutputSignal>,
    /// Every driven input.
    pub inputs: Vec<InputSignal>,
    /// Initialization: every input set, every output got, in dependency order.
    pub init_ops: Vec<Op>,
    /// Each communication point, before the steps.
    pub step_ops: Vec<Op>,
    /// Per component: its outputs batched by type, to read after a step. In
    /// Gauss-Seidel the outputs refreshed at each communication point are left
    /// out: their value after the step is overwritten by the refresh at the
    /// next point before anything reads or records it.
    pub outputs_of: Vec<Vec<Op>>,
}

impl Plan {
    /// Leaves out of the stepping the outputs nobody reads: a step then gets
    /// only the outputs `wanted` (recorded ones) and those that drive an
    /// input. Initialization still gets every output once.
    pub fn read_only(&mut self, wanted: &[bool]) {
        let mut read = wanted.to_vec();
        read.resize(self.outputs.len(), false);
        for i in &self.inputs {
            if let Source::Output(o) = i.source {
                read[o] = true;
            }
        }
        let keep = |ops: &mut Vec<Op>| {
            for op in ops.iter_mut() {
                if let Op::Get { vrs, slots, .. } = op {
                    let (v, s): (Vec<u32>, Vec<usize>) = vrs
                        .iter()
                        .zip(slots.iter())
                        .filter(|(_, slot)| read[**slot])
                        .map(|(v, s)| (*v, *s))
                        .unzip();
                    (*vrs, *slots) = (v, s);
                }
            }
            ops.retain(|op| !matches!(op, Op::Get { vrs, .. } if vrs.is_empty()));
        };
        keep(&mut self.step_ops);
        self.outputs_of.iter_mut().for_each(keep);
    }
}

impl Plan {
    /// Renumbers the output slots so that each list read after a component's
    /// step, and each refreshed at a communication point, is consecutive: an
    /// FMU's outputs then land where they are published, without a copy. The
    /// others follow in their order. Returns the new slot of each old one
    /// (a renumbering: every signal keeps its value, name and order in the
    /// results).
    pub fn compact(&mut self) -> Vec<usize> {
        let n = self.outputs.len();
        let mut pos = vec![usize::MAX; n];
        let mut next = 0;
        let mut place = |s: usize, pos: &mut Vec<usize>| {
            if pos[s] == usize::MAX {
                pos[s] = next;
                next += 1;
            }
        };
        for op in self.outputs_of.iter().flatten().chain(&self.step_ops) {
            if let Op::Get { slots, .. } = op {
                slots.iter().for_each(|s| place(*s, &mut pos));
            }
        }
        (0..n).for_each(|s| place(s, &mut pos));
        let relabel = |ops: &mut Vec<Op>| {
            for op in ops {
                match op {
                    Op::Get { slots, .. } => slots.iter_mut().for_each(|s| *s = pos[*s]),
                    Op::Set { sources, .. } => sources.iter_mut().for_each(|src| {
                        if let Source::Output(o) = src {
                            *o = pos[*o];
                        }
                    }),
                }
            }
        };
        relabel(&mut self.init_ops);
        relabel(&mut self.step_ops);
        self.outputs_of.iter_mut().for_each(relabel);
        for i in &mut self.inputs {
            if let Source::Output(o) = &mut i.source {
                *o = pos[*o];
            }
        }
        let mut outputs: Vec<Option<OutputSignal>> = vec![None; n];
        for (s, o) in self.outputs.drain(..).enumerate() {
            outputs[pos[s]] = Some(o);
        }
        self.outputs = outputs.into_iter().flatten().collect();
        pos
    }
}

/// A file binding resolved to its target input.
#[derive(Clone, Debug)]
pub struct FileTarget {
    /// Component index.
    pub comp: usize,
    /// Variable name.
    pub variable: String,
}

/// The index of the component `name`; the error, prefixed with `what`,
/// lists the components there are.
pub(crate) fn find(components: &[Component], name: &str, what: &str) -> Result<usize, MasterError> {
    components
        .iter()
        .position(|c| c.name == name)
        .ok_or_else(|| {
            let names: Vec<&str> = components.iter().map(|c| c.name.as_str()).collect();
            MasterError::system(format!(
                "{what}: no component '{name}' (components: {})",
                names.join(", ")
            ))
        })
}

fn push(ops: &mut Vec<Op>, op: Op) {
    // Merge with the previous operation of the same kind, component and type.
    match (ops.last_mut(), op) {
        (
            Some(Op::Set {
                comp,
                ty,
                vrs,
                sources,
            }),
            Op::Set {
                comp: c,
                ty: t,
                vrs: v,
                sources: s,
            },
        ) if *comp == c && *ty == t => {
            vrs.extend(v);
            sources.extend(s);
        }
        (
            Some(Op::Get {
                comp,
                ty,
                vrs,
                slots,
            }),
            Op::Get {
                comp: c,
                ty: t,
                vrs: v,
                slots: s,
            },
        ) if *comp == c && *ty == t => {
            vrs.extend(v);
            slots.extend(s);
        }
        (_, op) => ops.push(op),
    }
}

impl Plan {
    /// Builds the plan; checks connections (names, causality, types, inputs
    /// driven once) and, in Gauss-Seidel, that there is no algebraic loop.
    pub fn new(
        components: &[Component],
        connections: &[ConnectionSpec],
        files: &[FileTarget],
        mode: Mode,
    ) -> Result<Plan, MasterError> {
        let mut outputs = Vec::new();
        // Each component's outputs are consecutive: their slots, and the
        // slot of each by variable index (lookups per connection).
        let mut outputs_at: Vec<std::ops::Range<usize>> = Vec::new();
        let mut slot_of: HashMap<(usize, usize), usize> = HashMap::new();
        for (ci, c) in components.iter().enumerate() {
            let first = outputs.len();
            for v in c
                .fmu
                .md
                .variables
                .iter()
                .filter(|v| v.causality == armc_fmi2::Causality::Output)
            {
                if v.var_type == VarType::String {
                    continue;
                }
                slot_of.insert((ci, v.index), outputs.len());
                outputs.push(OutputSignal {
                    comp: ci,
                    var: v.clone(),
                    name: format!("{}.{}", c.name, v.name),
                    feedthrough: false,
                });
            }
            outputs_at.push(first..outputs.len());
        }
        let mut inputs: Vec<InputSignal> = Vec::new();
        let mut drive =
            |comp: usize, variable: &str, source: Source, what: &str| -> Result<(), MasterError> {
                let c = &components[comp];
                let v = c.variable(variable)?;
                if v.causality != armc_fmi2::Causality::Input {
                    return Err(MasterError::system(format!(
                        "{what}: {}.{variable} has causality {:?}, not input",
                        c.name, v.causality
                    )));
                }
                if v.var_type == VarType::String {
                    return Err(MasterError::system(format!(
                        "{what}: String inputs cannot be driven"
                    )));
                }
                if let Some(prev) = inputs
                    .iter()
                    .find(|i| i.comp == comp && i.var.name == variable)
                {
                    return Err(MasterError::system(format!(
                        "{what}: {} is already driven (by {:?})",
                        prev.name, prev.source
                    )));
                }
                inputs.push(InputSignal {
                    comp,
                    var: v.clone(),
                    name: format!("{}.{variable}", c.name),
                    source,
                });
                Ok(())
            };
        for k in connections {
            let what = format!(
                "connection {}.{} -> {}.{}",
                k.from_component, k.from_variable, k.to_component, k.to_variable
            );
            let from = find(components, &k.from_component, &what)?;
            let to = find(components, &k.to_component, &what)?;
            let src = components[from].variable(&k.from_variable)?;
            if src.causality != armc_fmi2::Causality::Output {
                return Err(MasterError::system(format!(
                    "{what}: {}.{} has causality {:?}, not output",
                    k.from_component, k.from_variable, src.causality
                )));
            }
            let dst = components[to].variable(&k.to_variable)?;
            if dst.var_type != src.var_type {
                return Err(MasterError::system(format!(
                    "{what}: type mismatch, {} to {}",
                    src.var_type.name(),
                    dst.var_type.name()
                )));
            }
            let slot = slot_of.get(&(from, src.index)).copied().ok_or_else(|| {
                MasterError::system(format!("{what}: String signals cannot be connected"))
            })?;
            drive(to, &k.to_variable, Source::Output(slot), &what)?;
        }
        for (fi, f) in files.iter().enumerate() {
            let what = format!("input file for {}.{}", components[f.comp].name, f.variable);
            drive(f.comp, &f.variable, Source::File(fi), &what)?;
        }

        // Feedthrough edges: input -> output of the same component.
        let n_out = outputs.len();
        let mut edges: Vec<Vec<usize>> = vec![Vec::new(); n_out + inputs.len()];
        for (ii, inp) in inputs.iter().enumerate() {
            for oi in outputs_at[inp.comp].clone() {
                let out = &mut outputs[oi];
                let md = &components[out.comp].fmu.md;
                let depends = match md.output_dependencies(&out.var) {
                    None => true,
                    Some(deps) => deps.contains(&inp.var.index),
                };
                if depends {
                    edges[n_out + ii].push(oi);
                    out.feedthrough = true;
                }
            }
            if let Source::Output(o) = inp.source {
                edges[o].push(n_out + ii);
            }
        }
        let order = match topological(&edges, |n| node_key(n, &outputs, &inputs)) {
            Ok(order) => order,
            Err(mut cycle) if mode == Mode::GaussSeidel => {
                // Start the report at the cycle's first output, in system order.
                cycle.pop();
                let first = (0..cycle.len())
                    .filter(|i| cycle[*i] < n_out)
                    .min_by_key(|i| node_key(cycle[*i], &outputs, &inputs))
                    .unwrap_or(0);
                cycle.rotate_left(first);
                cycle.push(cycle[0]);
                let names: Vec<&str> = cycle
                    .iter()
                    .map(|n| node_name(*n, &outputs, &inputs))
                    .collect();
                return Err(MasterError::system(format!(
                    "algebraic loop through direct feedthrough: {} (break it with a component without feedthrough, or run with --mode jacobi)",
                    names.join(" -> ")
                )));
            }
            // Jacobi has no same-step dependencies: any order will do.
            Err(_) => {
                let mut all: Vec<usize> = (0..edges.len()).collect();
                all.sort_by_key(|n| node_key(*n, &outputs, &inputs));
                all
            }
        };

        let (mut init_ops, mut step_ops) = (Vec::new(), Vec::new());
        for n in order {
            if n < n_out {
                let o = &outputs[n];
                let op = Op::Get {
                    comp: o.comp,
                    ty: o.var.var_type,
                    vrs: vec![o.var.value_reference],
                    slots: vec![n],
                };
                if o.feedthrough && mode == Mode::GaussSeidel {
                    push(&mut step_ops, op.clone());
                }
                push(&mut init_ops, op);
            } else {
                let i = &inputs[n - n_out];
                let op = Op::Set {
                    comp: i.comp,
                    ty: i.var.var_type,
                    vrs: vec![i.var.value_reference],
                    sources: vec![i.source],
                };
                push(&mut step_ops, op.clone());
                push(&mut init_ops, op);
            }
        }
        let mut outputs_of = vec![Vec::new(); components.len()];
        for (oi, o) in outputs.iter().enumerate() {
            if o.feedthrough && mode == Mode::GaussSeidel {
                continue;
            }
            push(
                &mut outputs_of[o.comp],
                Op::Get {
                    comp: o.comp,
                    ty: o.var.var_type,
                    vrs: vec![o.var.value_reference],
                    slots: vec![oi],
                },
            );
        }
        Ok(Plan {
            outputs,
            inputs,
            init_ops,
            step_ops,
            outputs_of,
        })
    }
}

/// Sort key: component, then outputs before inputs, then document order.
fn node_key(n: usize, outputs: &[OutputSignal], inputs: &[InputSignal]) -> (usize, usize, usize) {
    if n < outputs.len() {
        (outputs[n].comp, 0, outputs[n].var.index)
    } else {
        let i = &inputs[n - outputs.len()];
        (i.comp, 1, i.var.index)
    }
}

fn node_name<'a>(n: usize, outputs: &'a [OutputSignal], inputs: &'a [InputSignal]) -> &'a str {
    if n < outputs.len() {
        &outputs[n].name
    } else {
        &inputs[n - outputs.len()].name
    }
}

/// Kahn's algorithm, taking among ready nodes the smallest key, so the order is
/// deterministic. On a cycle returns one cycle (first node repeated at the end).
pub fn topological<K: Ord + Copy>(
    edges: &[Vec<usize>],
    key: impl Fn(usize) -> K,
) -> Result<Vec<usize>, Vec<usize>> {
    let n = edges.len();
    let mut indegree = vec![0usize; n];
    for targets in edges {
        for t in targets {
            indegree[*t] += 1;
        }
    }
    let mut ready: BinaryHeap<Reverse<(K, usize)>> = (0..n)
        .filter(|i| indegree[*i] == 0)
        .map(|i| Reverse((key(i), i)))
        .collect();
    let mut order = Vec::with_capacity(n);
    while let Some(Reverse((_, v))) = ready.pop() {
        order.push(v);
        for t in &edges[v] {
            indegree[*t] -= 1;
            if indegree[*t] == 0 {
                ready.push(Reverse((key(*t), *t)));
            }
        }
    }
    if order.len() == n {
        return Ok(order);
    }
    // A remaining node's in-degree counts only remaining predecessors, so
    // walking predecessors never stops and must close a cycle.
    let remaining: Vec<bool> = (0..n).map(|i| indegree[i] > 0).collect();
    let mut preds: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (v, targets) in edges.iter().enumerate() {
        for t in targets {
            if remaining[v] && remaining[*t] {
                preds[*t].push(v);
            }
        }
    }
    let start = (0..n).find(|i| remaining[*i]).expect("a node remains");
    let mut path = vec![start];
    let mut seen = vec![usize::MAX; n];
    seen[start] = 0;
    let mut v = start;
    loop {
        let prev = preds[v][0];
        if seen[prev] != usize::MAX {
            // path holds v_k <- ... ; the cycle runs forwards in reverse order.
            let mut cycle: Vec<usize> = path[seen[prev]..].to_vec();
            cycle.reverse();
            cycle.push(cycle[0]);
            return Err(cycle);
        }
        seen[prev] = path.len();
        path.push(prev);
        v = prev;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn output(comp: usize, k: usize) -> OutputSignal {
        OutputSignal {
            comp,
            var: ScalarVariable {
                name: format!("y{k}"),
                value_reference: k as u32,
                description: None,
                causality: armc_fmi2::Causality::Output,
                variability: armc_fmi2::Variability::Continuous,
                initial: armc_fmi2::Initial::Calculated,
                var_type: VarType::Real,
                start: None,
                min: None,
                max: None,
                unit: None,
                index: k + 1,
            },
            name: format!("c{comp}.y{k}"),
            feedthrough: false,
        }
    }

    fn get(comp: usize, slots: &[usize]) -> Op {
        Op::Get {
            comp,
            ty: VarType::Real,
            vrs: slots.iter().map(|s| *s as u32).collect(),
            slots: slots.to_vec(),
        }
    }

    /// Component 0 has outputs 0..6 of which it reads 1, 3, 4 after its
    /// step (2 and 5 unread, 0 refreshed at the point); component 1 reads 7
    /// and 6, in that order, and an input of 1 is driven by slot 3. After
    /// compacting, each read list is consecutive, every reference follows
    /// its signal, and the signals keep their names.
    #[test]
    fn compacting_makes_each_read_list_consecutive() {
        let outputs: Vec<OutputSignal> = (0..8).map(|k| output(usize::from(k >= 6), k)).collect();
        let set = Op::Set {
            comp: 1,
            ty: VarType::Real,
            vrs: vec![0],
            sources: vec![Source::Output(3)],
        };
        let mut plan = Plan {
            outputs: outputs.clone(),
            inputs: vec![InputSignal {
                comp: 1,
                var: output(1, 9).var,
                name: "c1.u".into(),
                source: Source::Output(3),
            }],
            init_ops: vec![get(0, &[0, 1, 2, 3, 4, 5]), set.clone(), get(1, &[6, 7])],
            step_ops: vec![get(0, &[0]), set],
            outputs_of: vec![vec![get(0, &[1, 3, 4])], vec![get(1, &[7, 6])]],
        };
        let pos = plan.compact();
        // After-step lists first, in order, then the point's, then the rest.
        assert_eq!(pos, vec![5, 0, 6, 1, 2, 7, 4, 3]);
        let slots = |op: &Op| match op {
            Op::Get { slots, .. } => slots.clone(),
            Op::Set { .. } => unreachable!(),
        };
        assert_eq!(slots(&plan.outputs_of[0][0]), vec![0, 1, 2]);
        assert_eq!(slots(&plan.outputs_of[1][0]), vec![3, 4]);
        assert_eq!(slots(&plan.step_ops[0]), vec![5]);
        assert!(
            matches!(&plan.step_ops[1], Op::Set { sources, .. } if sources == &[Source::Output(1)])
        );
        assert_eq!(plan.inputs[0].source, Source::Output(1));
        for (old, o) in outputs.iter().enumerate() {
            assert_eq!(plan.outputs[pos[old]].name, o.name);
        }
    }

    #[test]
    fn topological_order_is_deterministic() {
        // 2 -> 0 -> 1, 3 alone
        let edges = vec![vec![1], vec![], vec![0], vec![]];
        assert_eq!(topological(&edges, |i| i).unwrap(), vec![2, 0, 1, 3]);
    }

    #[test]
    fn a_cycle_is_named() {
        // 0 -> 1 -> 2 -> 1, 2 -> 4 (downstream of the cycle, no successor), 3 -> 0
        let edges = vec![vec![1], vec![2], vec![1, 4], vec![0], vec![]];
        let cycle = topological(&edges, |i| i).unwrap_err();
        assert!(
            cycle == vec![1, 2, 1] || cycle == vec![2, 1, 2],
            "{cycle:?}"
        );
        for w in cycle.windows(2) {
            assert!(edges[w[0]].contains(&w[1]), "{cycle:?} follows the edges");
        }
    }
}
