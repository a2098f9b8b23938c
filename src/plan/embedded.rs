//! The example network and kitchen of `subgraphs/`, built into the binary so that
//! `foon plan --goal "..."` works from any folder on a fresh machine. A test checks that this
//! list is the folder's `.txt` files.

/// `(name, text)` of every example subgraph.
pub const SUBGRAPHS: &[(&str, &str)] = &[
    (
        "subgraphs/01-scrambled_eggs.txt",
        include_str!("../../subgraphs/01-scrambled_eggs.txt"),
    ),
    (
        "subgraphs/02-pancakes.txt",
        include_str!("../../subgraphs/02-pancakes.txt"),
    ),
    (
        "subgraphs/03-greek_salad.txt",
        include_str!("../../subgraphs/03-greek_salad.txt"),
    ),
    (
        "subgraphs/04-tomato_soup.txt",
        include_str!("../../subgraphs/04-tomato_soup.txt"),
    ),
    (
        "subgraphs/05-grilled_cheese_sandwich.txt",
        include_str!("../../subgraphs/05-grilled_cheese_sandwich.txt"),
    ),
    (
        "subgraphs/06-omelette.txt",
        include_str!("../../subgraphs/06-omelette.txt"),
    ),
    (
        "subgraphs/07-fried_rice.txt",
        include_str!("../../subgraphs/07-fried_rice.txt"),
    ),
    (
        "subgraphs/08-guacamole.txt",
        include_str!("../../subgraphs/08-guacamole.txt"),
    ),
    (
        "subgraphs/09-french_toast.txt",
        include_str!("../../subgraphs/09-french_toast.txt"),
    ),
    (
        "subgraphs/10-spaghetti_with_tomato_sauce.txt",
        include_str!("../../subgraphs/10-spaghetti_with_tomato_sauce.txt"),
    ),
    (
        "subgraphs/11-mashed_potato.txt",
        include_str!("../../subgraphs/11-mashed_potato.txt"),
    ),
];

pub const KITCHEN: (&str, &str) = (
    "subgraphs/kitchen.json",
    include_str!("../../subgraphs/kitchen.json"),
);

pub const MOTIONS: (&str, &str) = (
    "subgraphs/motions.tsv",
    include_str!("../../subgraphs/motions.tsv"),
);
