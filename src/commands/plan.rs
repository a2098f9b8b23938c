//! `foon plan`: how to make goals from a kitchen, as task trees a robot can execute.

use super::{CommandResult, Console, Status, write_file};
use crate::json::ObjectRecord;
use crate::output::atomic::WriteOptions;
use crate::output::human;
use crate::output::plural::count;
use crate::plan::{Algorithm, Cost, GoalMatch, Outcome, planner::Planner};
use crate::workspace::{self, InputError};
use crate::{FileId, SourceDb};
use std::path::{Path, PathBuf};

/// The options of `foon plan`.
#[derive(Clone, Debug, clap::Args)]
pub struct PlanArgs {
    /// Merged networks or folders of subgraphs (merged in memory). Default: the bundled examples.
    #[arg(long, value_name = "PATH")]
    pub network: Vec<PathBuf>,
    /// The kitchen: a JSON array of {label, states, ingredients, container}.
    #[arg(long, value_name = "FILE")]
    pub kitchen: Option<PathBuf>,
    /// Success-rate file (`motion⇥rate` lines).
    #[arg(long, value_name = "FILE")]
    pub motions: Option<PathBuf>,
    /// The goal object's label.
    #[arg(
        long,
        conflicts_with = "goals",
        required_unless_present = "goals",
        value_parser = clap::builder::NonEmptyStringValueParser::new()
    )]
    pub goal: Option<String>,
    /// A state of the goal (repeatable); `on [plate]` and `mixed {a,b}` forms are understood.
    #[arg(long = "state", value_name = "STATE", requires = "goal")]
    pub states: Vec<String>,
    /// An ingredient the goal contains (repeatable).
    #[arg(long = "ingredient", value_name = "LABEL", requires = "goal")]
    pub ingredients: Vec<String>,
    /// The container the goal is in.
    #[arg(long, requires = "goal")]
    pub container: Option<String>,
    /// Goals file: a JSON array of {label, states, ingredients, container}.
    #[arg(long, value_name = "FILE")]
    pub goals: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = AlgorithmChoice::Optimal)]
    pub algorithm: AlgorithmChoice,
    /// What `optimal` and `minimal` minimise: units (`steps`) or -ln of the success rates
    /// (`success`).
    #[arg(long, value_enum, default_value_t = CostChoice::Steps)]
    pub cost: CostChoice,
    /// Seconds `minimal` may search per goal; then it prints the best plan found and the
    /// proven lower bound.
    #[arg(long, value_name = "SECONDS", value_parser = parse_seconds, default_value = "10")]
    pub time_limit: std::time::Duration,
    #[arg(long, value_enum, default_value_t = PlanFormat::Txt)]
    pub format: PlanFormat,
    /// Write here (atomically); with several goals or `--algorithm all`, a folder.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Replace a read-only file, or write a hard-linked one in place (keeping its links).
    #[arg(long)]
    pub force: bool,
    /// List the units skipped for lint errors.
    #[arg(long)]
    pub verbose: bool,
}

impl PlanArgs {
    /// The goal of `--goal`, `--state`, `--ingredient` and `--container`, if one is given.
    pub fn goal_record(&self) -> Option<ObjectRecord> {
        self.goal.as_ref().map(|label| ObjectRecord {
            label: label.clone(),
            states: self.states.clone(),
            ingredients: self.ingredients.clone(),
            container: self.container.clone(),
        })
    }
}

/// `--algorithm`: one of the planner's algorithms, or all of them compared in a table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum AlgorithmChoice {
    Bfs,
    Ids,
    SuccessRate,
    FewestInputs,
    Optimal,
    Minimal,
    All,
}

impl AlgorithmChoice {
    /// The algorithms to run.
    pub fn algorithms(self) -> Vec<Algorithm> {
        match self {
            AlgorithmChoice::Bfs => vec![Algorithm::Bfs],
            AlgorithmChoice::Ids => vec![Algorithm::Ids],
            AlgorithmChoice::SuccessRate => vec![Algorithm::SuccessRate],
            AlgorithmChoice::FewestInputs => vec![Algorithm::FewestInputs],
            AlgorithmChoice::Optimal => vec![Algorithm::Optimal],
            AlgorithmChoice::Minimal => vec![Algorithm::Minimal],
            AlgorithmChoice::All => Algorithm::ALL.to_vec(),
        }
    }
}

/// `--cost`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum CostChoice {
    Steps,
    Success,
}

impl From<CostChoice> for Cost {
    fn from(choice: CostChoice) -> Cost {
        match choice {
            CostChoice::Steps => Cost::Steps,
            CostChoice::Success => Cost::Success,
        }
    }
}

/// `--format` of a plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PlanFormat {
    Txt,
    Json,
    Dot,
}

impl PlanFormat {
    /// The extension of a plan file in this format.
    fn extension(self) -> &'static str {
        match self {
            PlanFormat::Txt => "txt",
            PlanFormat::Json => "json",
            PlanFormat::Dot => "dot",
        }
    }
}

/// Merges a network in memory for planning and reporting: units with lint errors are dropped
/// (the caller says so) and the vocabulary checks are left to `foon lint`.
pub(crate) fn merge_network(db: &SourceDb) -> Result<crate::merge::Merged, super::Error> {
    let options = crate::merge::MergeOptions {
        skip_invalid: true,
        skip_vocabulary: true,
        skip_copy_notes: true,
        ..Default::default()
    };
    crate::merge::merge(db, &options).map_err(|_| "the network could not be read".into())
}

fn parse_seconds(text: &str) -> Result<std::time::Duration, String> {
    match text.parse::<f64>() {
        Ok(s) if s.is_finite() && s > 0.0 => Ok(std::time::Duration::from_secs_f64(s)),
        _ => Err(format!("`{text}` is not a positive number of seconds")),
    }
}

/// Reads a JSON list of `{label, states, ingredients, container}` (a kitchen or goals file),
/// checked as `foon lint` checks it: its findings are printed, and an error stops the plan.
fn read_objects(
    db: &mut SourceDb,
    path: &Path,
    console: &mut Console,
) -> Result<Result<Vec<ObjectRecord>, Status>, InputError> {
    use crate::json::objects::{ObjectList, read_list};
    let id = db.add(workspace::read_source(path)?);
    match read_list(db.get(id), id) {
        ObjectList::Read {
            records,
            diagnostics,
        } => {
            if !diagnostics.is_empty() {
                let _ = console.diagnostics(db, &diagnostics);
            }
            let errors = diagnostics
                .iter()
                .any(|d| d.severity == crate::diagnostic::Severity::Error);
            Ok(if errors {
                Err(Status::Findings)
            } else {
                Ok(records)
            })
        }
        ObjectList::Subgraph => {
            errln!(
                console,
                "error: {} is a subgraph, not a list of objects",
                path.display()
            );
            Ok(Err(Status::Usage))
        }
        ObjectList::Unreadable(d) => {
            // Unreadable is unreadable: the same exit code as a missing file.
            let _ = console.diagnostics(db, &[d]);
            Ok(Err(Status::Usage))
        }
    }
}

/// A plan document of one goal and algorithm, in the format asked for (the explanation, in
/// JSON, when there is no plan).
pub struct PlanDocument<'a> {
    /// The goal's file name: its label as [`crate::output::file_name::stem`] writes it,
    /// numbered when two goals share it.
    pub file_stem: &'a str,
    pub algorithm: Algorithm,
    pub text: &'a str,
    /// Whether the run makes several documents (several goals, or `--algorithm all`), so that
    /// `-o` names a folder.
    pub one_of_many: bool,
}

impl PlanDocument<'_> {
    /// Its file name in the output folder: `{stem}.{algorithm}.{extension}`.
    pub fn file_name(&self, format: PlanFormat) -> String {
        format!(
            "{}.{}.{}",
            self.file_stem,
            self.algorithm.name(),
            format.extension()
        )
    }
}

/// `foon plan`: [`plan_each`], with each document written to the output folder, the output
/// file or stdout.
pub fn run(args: &PlanArgs, console: &mut Console) -> CommandResult {
    let write_options = WriteOptions { force: args.force };
    let mut stdout = String::new();
    let status = plan_each(args, console, &mut |document| {
        match (&args.output, document.one_of_many) {
            (Some(dir), true) => write_file(
                &dir.join(document.file_name(args.format)),
                document.text,
                write_options,
            )?,
            (Some(path), false) => write_file(path, document.text, write_options)?,
            (None, _) => stdout.push_str(document.text),
        }
        Ok(())
    })?;
    // With `--algorithm all`, stdout has the comparison table instead.
    if args.algorithm != AlgorithmChoice::All {
        console.out(&stdout)?;
    }
    Ok(status)
}

/// Plans every goal of `args` with every algorithm asked for, reporting on stderr as `foon plan`
/// does, and hands each plan document to `emit`; with `--algorithm all` the comparison table
/// goes to stdout. Every goal is matched before any is planned.
pub fn plan_each(
    args: &PlanArgs,
    console: &mut Console,
    emit: &mut dyn FnMut(PlanDocument<'_>) -> Result<(), super::Error>,
) -> CommandResult {
    let mut db = SourceDb::new();
    let bundled = args.network.is_empty() && args.kitchen.is_none();
    // The network: merged in memory, invalid units skipped with one warning line.
    let mut network_db = SourceDb::new();
    let mut configured_motions = None;
    if bundled {
        for (name, text) in crate::plan::embedded::SUBGRAPHS {
            network_db.add(crate::Source::new(*name, *text));
        }
    } else {
        if args.network.is_empty() {
            return Err(
                "--kitchen needs --network (without both, the bundled examples are used)".into(),
            );
        }
        let (files, motions) = super::configured_inputs(&args.network)?;
        configured_motions = motions;
        // Mapped, unless the output is one of them (written in place with --force, it would
        // change under the report's excerpts).
        let reading = match &args.output {
            Some(out) if files.iter().any(|f| workspace::same_file(f, out)) => {
                workspace::Reading::Copy
            }
            _ => workspace::Reading::Map,
        };
        network_db = workspace::read_files_as(&files, reading, &|| {})?;
        if network_db.is_empty() {
            return Err(super::no_inputs(&args.network));
        }
    }
    let merged = merge_network(&network_db)?;
    if !merged.dropped.is_empty() {
        errln!(
            console,
            "warning: {} with lint errors skipped (`foon lint` explains them)",
            count(merged.dropped.len(), "unit", "units")
        );
        if args.verbose {
            for p in &merged.dropped {
                errln!(
                    console,
                    "  skipped: {}:{}",
                    human::escape(&network_db.get(p.file).name),
                    p.line
                );
            }
        }
    }
    let names: Vec<String> = network_db.iter().map(|(_, s)| s.name.clone()).collect();
    // The units skipped for lint errors, read again for explanations; then the network's text
    // is no longer needed (it is as large as the file) and is freed before planning.
    let skipped = {
        let name = |f: FileId| crate::plan::planner::file_name(&names, f);
        crate::plan::skipped::skipped_units(&network_db, &merged.dropped, &name)
    };
    drop(network_db);
    // Of the merge, planning needs only the network.
    let crate::merge::Merged {
        network,
        sources,
        diagnostics,
        ..
    } = merged;
    drop((sources, diagnostics));
    // The kitchen and the rates.
    let kitchen = if bundled {
        let (name, text) = crate::plan::embedded::KITCHEN;
        let id = db.add(crate::Source::new(name, text));
        match crate::json::read(db.get(id), id, &mut crate::model::Network::new()) {
            Ok(crate::json::JsonContent::Objects(list)) => list,
            _ => return Err("the bundled kitchen does not read".into()),
        }
    } else {
        let Some(path) = &args.kitchen else {
            return Err("--network needs --kitchen FILE".into());
        };
        match read_objects(&mut db, path, console)? {
            Ok(list) => list,
            Err(code) => return Ok(code),
        }
    };
    let rates = match (
        args.motions.as_ref().or(configured_motions.as_ref()),
        bundled,
    ) {
        (Some(path), _) => {
            let (table, found) = super::read_rates(&mut db, path)?;
            if found.iter().any(|d| d.severity == crate::Severity::Error) {
                console.diagnostics(&db, &found)?;
                return Ok(Status::Findings);
            }
            Some(table)
        }
        (None, true) => {
            let (name, text) = crate::plan::embedded::MOTIONS;
            let id = db.add(crate::Source::new(name, text));
            Some(crate::motions::parse_rates(db.get(id), id).0)
        }
        (None, false) => None,
    };
    let goals: Vec<ObjectRecord> = match (args.goal_record(), &args.goals) {
        (Some(goal), _) => vec![goal],
        (None, Some(path)) => match read_objects(&mut db, path, console)? {
            Ok(list) if list.is_empty() => {
                return Err(format!("{} lists no goals", path.display()).into());
            }
            Ok(list) => list,
            Err(code) => return Ok(code),
        },
        (None, None) => return Err("give --goal LABEL or --goals FILE".into()),
    };
    let algorithms = args.algorithm.algorithms();
    let cost = Cost::from(args.cost);
    if rates.is_none()
        && algorithms
            .iter()
            .any(|a| a.needs_rates(cost) && args.algorithm != AlgorithmChoice::All)
    {
        return Err("this algorithm ranks by success rate: give --motions FILE".into());
    }
    let mut planner = Planner::new(network, names, &kitchen, rates);
    let goal_ids: Vec<crate::model::ObjectId> = goals.iter().map(|g| planner.intern(g)).collect();
    let (problem, reach) = planner.prepare();
    let names = |f: FileId| planner.name(f);
    let several = goals.len() > 1 || algorithms.len() > 1;
    if let (Some(dir), true) = (&args.output, several) {
        std::fs::create_dir_all(dir).map_err(|error| InputError {
            path: dir.clone(),
            error,
        })?;
    }
    let mut exit = Status::Success;
    let mut table = Vec::new();
    // Output file names: the goal's label, numbered when two goals share it.
    let mut stems: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    // Every goal is matched before any is planned: an ambiguous goal is a usage error, and
    // then nothing is planned or printed for any goal.
    let matches: Vec<(GoalMatch, Option<String>)> = goal_ids
        .iter()
        .map(|&wanted| crate::plan::resolve_goal_noting(&problem, wanted))
        .collect();
    let mut ambiguous = false;
    for (record, (matched, _)) in goals.iter().zip(&matches) {
        if let GoalMatch::Ambiguous(list) = matched {
            ambiguous = true;
            errln!(
                console,
                "error: goal `{}` matches {} objects; select one with:",
                record.label,
                list.len()
            );
            for o in list.iter().copied() {
                errln!(
                    console,
                    "  foon plan {} ...   # {}",
                    crate::plan::planner::goal_arguments(problem.network, o),
                    problem.network.describe(o)
                );
            }
        }
    }
    if ambiguous {
        if goals.len() > 1 {
            errln!(
                console,
                "nothing was planned: every goal of --goals must select one object"
            );
        }
        return Ok(Status::Usage);
    }
    let settings = crate::plan::Settings {
        cost,
        rates: planner.rates.as_ref(),
        names: &names,
        time_limit: Some(args.time_limit),
        skipped: &skipped,
    };
    for ((record, &wanted), (matched, note)) in goals.iter().zip(&goal_ids).zip(matches) {
        if let Some(note) = note {
            errln!(console, "note: {note}");
        }
        let file_stem = {
            let stem = crate::output::file_name::stem(&record.label);
            let count = stems.entry(stem.clone()).or_insert(0usize);
            *count += 1;
            if *count == 1 {
                stem
            } else {
                format!("{stem}-{count}")
            }
        };
        let goal = match matched {
            GoalMatch::Found(goal) => goal,
            GoalMatch::Ambiguous(_) => unreachable!("ambiguous goals end the run above"),
            GoalMatch::NotInNetwork(closest) => {
                let description = problem.network.describe(wanted);
                errln!(
                    console,
                    "error: no unit of the network makes `{description}`"
                );
                let skipped_makers: Vec<crate::plan::explain::Maker> = skipped
                    .iter()
                    .filter(|u| u.outputs.contains(&description))
                    .map(|u| u.maker.clone())
                    .collect();
                for maker in &skipped_makers {
                    errln!(
                        console,
                        "  `{}` at {}:{} would make it, but was skipped for lint errors (`foon lint` explains them)",
                        maker.motion,
                        maker.file,
                        maker.line
                    );
                }
                if !closest.is_empty() {
                    errln!(
                        console,
                        "the closest objects it makes: {}",
                        closest.join("; ")
                    );
                }
                exit = exit.max(Status::Findings);
                if args.format == PlanFormat::Json {
                    let missing = if skipped_makers.is_empty() {
                        Vec::new()
                    } else {
                        vec![crate::plan::explain::Missing {
                            object: description.clone(),
                            distance: 0,
                            made_by_none: true,
                            kitchen_has: Vec::new(),
                            kitchen_has_more: 0,
                            self_loops: Vec::new(),
                            skipped_makers,
                        }]
                    };
                    let explanation = crate::plan::explain::Explanation {
                        note: Some(format!("no unit of the network makes {description}")),
                        closest,
                        missing,
                        ..Default::default()
                    };
                    let outcome = Outcome::NoPlan(explanation);
                    for &algorithm in &algorithms {
                        let text = serde_json::to_string_pretty(&crate::plan::output::document(
                            &problem,
                            &outcome,
                            &description,
                            algorithm,
                            cost,
                            &names,
                        ))? + "\n";
                        emit(PlanDocument {
                            file_stem: &file_stem,
                            algorithm,
                            text: &text,
                            one_of_many: several,
                        })?;
                    }
                }
                continue;
            }
        };
        let description = problem.network.describe(goal);
        let mut explained: Option<String> = None;
        for &algorithm in &algorithms {
            let rates = planner.rates.as_ref();
            if algorithm.needs_rates(cost) && rates.is_none() {
                table.push((
                    description.clone(),
                    algorithm,
                    Err("needs --motions"),
                    std::time::Duration::ZERO,
                ));
                continue;
            }
            let started = std::time::Instant::now();
            let outcome = crate::plan::plan_with(&problem, &reach, goal, algorithm, &settings);
            let elapsed = started.elapsed();
            let text = match (&outcome, args.format) {
                (_, PlanFormat::Json) => {
                    serde_json::to_string_pretty(&crate::plan::output::document(
                        &problem,
                        &outcome,
                        &description,
                        algorithm,
                        cost,
                        &names,
                    ))? + "\n"
                }
                (Outcome::Plan(p), PlanFormat::Txt) => {
                    crate::plan::output::to_text(&problem, p, &description)
                }
                (Outcome::Plan(p), PlanFormat::Dot) => {
                    crate::plan::output::to_dot(&problem, p, &description)
                }
                (Outcome::NoPlan(_), _) => String::new(),
            };
            match &outcome {
                Outcome::Plan(p) => {
                    let success = p.success.map_or_else(|| "unknown".to_string(), format_rate);
                    errln!(
                        console,
                        "{}: {} via {}: {}, {}, success {success}, depth {}, tree cost {:.3} ({}){}",
                        if several { "plan" } else { "plan found" },
                        description,
                        algorithm.name(),
                        count(p.steps.len(), "unit", "units"),
                        count(p.kitchen_items, "kitchen item", "kitchen items"),
                        p.depth,
                        p.cost,
                        crate::plan::output::cost_name(cost),
                        crate::plan::output::optimality_note(p, cost)
                    );
                }
                Outcome::NoPlan(explanation) => {
                    // The heuristics agree when no plan exists: each explanation is printed once.
                    let text = explanation.to_text(&description);
                    if explained.as_deref() != Some(text.as_str()) {
                        console.err(&text);
                        explained = Some(text);
                    }
                    exit = exit.max(Status::Findings);
                }
            }
            table.push((
                description.clone(),
                algorithm,
                match &outcome {
                    Outcome::Plan(p) => Ok(p.clone()),
                    _ => Err("none"),
                },
                elapsed,
            ));
            if text.is_empty() {
                continue;
            }
            emit(PlanDocument {
                file_stem: &file_stem,
                algorithm,
                text: &text,
                one_of_many: several,
            })?;
        }
    }
    if args.algorithm == AlgorithmChoice::All {
        console.out(&(comparison_table(&table) + "\n"))?;
    }
    // Freeing a large network's graph and units would only delay the exit (a tenth of a
    // second at 1M units): freed off this thread.
    let crate::plan::Problem {
        steps,
        producers,
        consumers,
        kitchen,
        ..
    } = problem;
    crate::dispose::dispose((steps, producers, consumers, kitchen, reach));
    crate::dispose::dispose(planner);
    Ok(exit)
}

type Row = (
    String,
    crate::plan::Algorithm,
    Result<crate::plan::Plan, &'static str>,
    std::time::Duration,
);

/// The seed's comparison: one row per goal and algorithm.
fn comparison_table(rows: &[Row]) -> String {
    let mut out = format!(
        "{:<40} {:<14} {:>6} {:>8} {:>9} {:>6} {:>10}  {}\n",
        "goal", "algorithm", "units", "kitchen", "success", "depth", "time", "minimal"
    );
    for (goal, algorithm, plan, elapsed) in rows {
        let goal: String = goal.chars().take(40).collect();
        match plan {
            Ok(p) => {
                let success = p.success.map_or_else(|| "-".to_string(), format_rate);
                // `minimal`'s proof: proven, or the lower bound reached in the time limit.
                let proof = match p.optimality {
                    Some(o) if o.proven => "proven".to_string(),
                    Some(o) => format!(">= {:.3}", o.lower_bound),
                    None => "-".to_string(),
                };
                out.push_str(&format!(
                    "{goal:<40} {:<14} {:>6} {:>8} {success:>9} {:>6} {:>8.2}ms  {proof}\n",
                    algorithm.name(),
                    p.steps.len(),
                    p.kitchen_items,
                    p.depth,
                    elapsed.as_secs_f64() * 1000.0
                ));
            }
            Err(why) => out.push_str(&format!("{goal:<40} {:<14} {why}\n", algorithm.name())),
        }
    }
    out
}

/// A product of rates: fixed below 1 down to 0.001, scientific after that.
fn format_rate(rate: f64) -> String {
    if rate >= 0.001 || rate == 0.0 {
        format!("{rate:.4}")
    } else {
        format!("{rate:.2e}")
    }
}
