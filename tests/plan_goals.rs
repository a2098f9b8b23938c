//! Goal matching through its indexes: the messages for goals the network does not make (the
//! "closest objects" hint, the match without case) and the `--algorithm all` table are exactly
//! what they were when every goal scanned the network's objects.

use assert_cmd::Command;
use std::path::PathBuf;

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/plan")
}

/// `foon plan` on the pancakes fixture: exit code, stdout, stderr.
fn plan(args: &[&str]) -> (i32, String, String) {
    let out = Command::cargo_bin("foon")
        .expect("the foon binary is built")
        .current_dir(fixtures())
        .args(["--color", "never", "plan"])
        .args([
            "--network",
            "pancakes.txt",
            "--kitchen",
            "pancakes.kitchen.json",
        ])
        .args(args)
        .output()
        .expect("foon runs");
    (
        out.status.code().expect("an exit code"),
        String::from_utf8(out.stdout).expect("UTF-8"),
        String::from_utf8(out.stderr).expect("UTF-8"),
    )
}

#[test]
fn goals_the_network_does_not_make_get_the_same_messages() {
    let cases: [(&str, i32, &str); 7] = [
        (
            "pancakes",
            1,
            "error: no unit of the network makes `pancakes`\n\
             the closest objects it makes: pancake (contains {maple syrup}, cooked, on [plate]); \
             pancake (cooked, in [frying pan]); pancake (cooked, in [lunch box]); pancake (cooked, \
             on [plate])\n",
        ),
        (
            "pancake batter",
            1,
            "error: no unit of the network makes `pancake batter`\n\
             the closest objects it makes: pancake (contains {maple syrup}, cooked, on [plate]); \
             pancake (cooked, in [frying pan]); pancake (cooked, in [lunch box]); pancake (cooked, \
             on [plate])\n",
        ),
        (
            "battter",
            1,
            "error: no unit of the network makes `battter`\n\
             the closest objects it makes: batter (in [bowl], mixed)\n",
        ),
        ("flour", 1, "error: no unit of the network makes `flour`\n"),
        (
            "maple syrop",
            1,
            "error: no unit of the network makes `maple syrop`\n",
        ),
        ("x", 1, "error: no unit of the network makes `x`\n"),
        (
            "Pancake",
            2,
            "error: goal `Pancake` matches 2 objects; select one with:\n  \
             foon plan --goal pancake --state cooked --state 'on [plate]' --ingredient 'maple \
             syrup' ...   # pancake (contains {maple syrup}, cooked, on [plate])\n  \
             foon plan --goal pancake --container 'lunch box' --state cooked ...   # pancake \
             (cooked, in [lunch box])\n",
        ),
    ];
    for (goal, code, stderr) in cases {
        let (got_code, stdout, got) = plan(&["--motions", "motions.tsv", "--goal", goal]);
        assert_eq!((got_code, got.as_str()), (code, stderr), "--goal {goal:?}");
        assert!(stdout.is_empty(), "--goal {goal:?}: {stdout}");
    }
    let (code, _, stderr) = plan(&["--motions", "motions.tsv", "--goal", "Batter"]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(
        stderr,
        "note: no object is labelled `Batter`; matched the label without case: `batter`\n\
         plan found: batter (in [bowl], mixed) via optimal: 1 unit, 3 kitchen items, success \
         0.9000, depth 1, tree cost 1.000 (steps)\n"
    );
}

#[test]
fn many_unknown_goals_in_one_run_each_get_their_message() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let goals = dir.path().join("goals.json");
    let mut records: Vec<serde_json::Value> = (0..2_000)
        .map(|i| serde_json::json!({"label": format!("no such thing {i}")}))
        .collect();
    records.push(serde_json::json!({"label": "battter"}));
    std::fs::write(&goals, serde_json::to_string(&records).unwrap()).unwrap();
    let (code, stdout, stderr) = plan(&["--goals", goals.to_str().unwrap()]);
    assert_eq!(code, 1, "{stderr}");
    assert!(stdout.is_empty(), "{stdout}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 2_002, "{stderr}");
    for (i, line) in lines.iter().take(2_000).enumerate() {
        assert_eq!(
            *line,
            format!("error: no unit of the network makes `no such thing {i}`")
        );
    }
    assert_eq!(
        lines[2_001],
        "the closest objects it makes: batter (in [bowl], mixed)"
    );
}

/// The comparison table with the time column blanked (it is measured).
fn without_times(table: &str) -> String {
    table
        .lines()
        .map(|line| match line.find("ms  ") {
            // `{:>8.2}ms`: the number right-aligned in eight characters.
            Some(end) => {
                let start = end.saturating_sub(8);
                format!("{}TIME{}", &line[..start], &line[end + 2..])
            }
            None => line.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_algorithm_all_table_is_unchanged() {
    let goal = [
        "--goal",
        "pancake",
        "--state",
        "cooked",
        "--state",
        "on [plate]",
        "--ingredient",
        "maple syrup",
        "--algorithm",
        "all",
    ];
    let (code, stdout, stderr) = plan(&[&["--motions", "motions.tsv"][..], &goal].concat());
    assert_eq!(code, 0, "{stderr}");
    let row = |algorithm: &str, success: &str, minimal: &str| {
        format!(
            "pancake (contains {{maple syrup}}, cooked, {algorithm:<14} {:>6} {:>8} {success:>9} \
             {:>6} TIME  {minimal}",
            4, 6, 4
        )
    };
    let expected = [
        format!(
            "{:<40} {:<14} {:>6} {:>8} {:>9} {:>6} {:>10}  minimal",
            "goal", "algorithm", "units", "kitchen", "success", "depth", "time"
        ),
        row("bfs", "0.5386", "-"),
        row("ids", "0.5386", "-"),
        row("success-rate", "0.5386", "-"),
        row("fewest-inputs", "0.5386", "-"),
        row("optimal", "0.5386", "-"),
        row("minimal", "0.5386", "proven"),
        String::new(),
    ]
    .join("\n");
    assert_eq!(without_times(&stdout), expected);
    for algorithm in ["bfs", "ids", "success-rate", "fewest-inputs", "optimal"] {
        let line = format!(
            "plan: pancake (contains {{maple syrup}}, cooked, on [plate]) via {algorithm}: 4 \
             units, 6 kitchen items, success 0.5386, depth 4, tree cost 4.000 (steps)"
        );
        assert!(stderr.lines().any(|l| l == line), "{line}\n{stderr}");
    }
    // Without rates, `success-rate` is `needs --motions` and no success is known.
    let (code, stdout, _) = plan(&goal);
    assert_eq!(code, 0);
    let table = without_times(&stdout);
    assert!(
        table.contains("pancake (contains {maple syrup}, cooked, success-rate   needs --motions\n"),
        "{table}"
    );
    let minimal = format!(
        "pancake (contains {{maple syrup}}, cooked, {:<14} {:>6} {:>8} {:>9} {:>6} TIME  proven",
        "minimal", 4, 6, "-", 4
    );
    assert!(table.lines().any(|l| l == minimal), "{minimal}\n{table}");
}
