//! The schema's enum spellings against the Rust enums. Each enum is spelled once in Rust
//! (`profeasm_core::domain`) and once more in the CHECK list of every column that stores it,
//! which applied migrations can no longer change: these tests hold the two equal.
//!
//! They read the schema the embedded migrations leave (SQLite's own `sqlite_schema`, so a
//! column added by `ALTER TABLE` or a table rebuilt by a later migration counts as it ends up;
//! for PostgreSQL, the `CREATE TABLE` statements of its migrations)
//! and find in each table's SQL:
//! - every `CHECK (<column> IN ('a', 'b', ...))`, the whole domain of an enum column, which
//!   must list exactly the spellings of the enum [`enum_columns`] maps the column to, and must
//!   have a mapping, so a new enum column cannot be forgotten;
//! - every other string literal an enum column is compared with (`=`, `<>`, `!=`, a nested
//!   `IN` list) or defaults to, which must be one of its enum's spellings.

use super::POSTGRES_MIGRATIONS;
use profeasm_core::domain::{
    InterpolationProfile, JobKind, JobStatus, Model, RecordingKind, Source,
};
use std::collections::{BTreeMap, BTreeSet};
use std::iter::Peekable;
use std::str::Chars;

/// The spellings of an enum's variants, in declaration order.
macro_rules! spellings {
    ($enum:ty) => {
        <$enum>::ALL
            .iter()
            .map(|variant| variant.as_str())
            .collect::<Vec<&'static str>>()
    };
}

/// Every enum column, (table, column), with the spellings of the enum it stores.
fn enum_columns() -> BTreeMap<(&'static str, &'static str), Vec<&'static str>> {
    BTreeMap::from([
        (("robots", "model"), spellings!(Model)),
        (
            ("robots", "interpolation"),
            spellings!(InterpolationProfile),
        ),
        (("recordings", "kind"), spellings!(RecordingKind)),
        (("recordings", "source"), spellings!(Source)),
        (("jobs", "kind"), spellings!(JobKind)),
        (("jobs", "status"), spellings!(JobStatus)),
        (("trials", "source"), spellings!(Source)),
        (("experiments", "status"), spellings!(JobStatus)),
    ])
}

/// One token of SQL, as far as finding literals needs.
#[derive(Debug, Clone, PartialEq)]
enum Token {
    /// A keyword or an identifier, quoted or not.
    Word(String),
    /// A string literal, its quotes removed.
    Text(String),
    /// A number, an operator or a punctuation mark.
    Other(String),
}

impl Token {
    fn is_word(&self, word: &str) -> bool {
        matches!(self, Token::Word(w) if w.eq_ignore_ascii_case(word))
    }

    fn is(&self, other: &str) -> bool {
        matches!(self, Token::Other(o) if o == other)
    }
}

/// SQL as tokens, without white space and comments.
fn tokens(sql: &str) -> Vec<Token> {
    let mut out = Vec::new();
    let mut chars = sql.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            c if c.is_whitespace() => {}
            '-' if chars.peek() == Some(&'-') => {
                chars.by_ref().find(|&c| c == '\n');
            }
            '/' if chars.peek() == Some(&'*') => {
                chars.next();
                let mut previous = ' ';
                for c in chars.by_ref() {
                    if previous == '*' && c == '/' {
                        break;
                    }
                    previous = c;
                }
            }
            '\'' => out.push(Token::Text(quoted(&mut chars, '\''))),
            '"' | '`' => out.push(Token::Word(quoted(&mut chars, c))),
            '[' => out.push(Token::Word(
                chars.by_ref().take_while(|&c| c != ']').collect(),
            )),
            c if c.is_alphanumeric() || c == '_' => {
                let mut word = c.to_string();
                while let Some(&c) = chars.peek()
                    && (c.is_alphanumeric() || c == '_' || c == '.')
                {
                    word.push(c);
                    chars.next();
                }
                out.push(if c.is_ascii_digit() {
                    Token::Other(word)
                } else {
                    Token::Word(word)
                });
            }
            c => {
                let mut operator = c.to_string();
                if let Some(&n) = chars.peek()
                    && matches!((c, n), ('<', '>' | '=') | ('>' | '!' | '=', '='))
                {
                    operator.push(n);
                    chars.next();
                }
                out.push(Token::Other(operator));
            }
        }
    }
    out
}

/// The rest of a quoted string or identifier; a doubled quote stands for one.
fn quoted(chars: &mut Peekable<Chars<'_>>, quote: char) -> String {
    let mut text = String::new();
    while let Some(c) = chars.next() {
        if c != quote {
            text.push(c);
        } else if chars.peek() == Some(&quote) {
            chars.next();
            text.push(quote);
        } else {
            return text;
        }
    }
    panic!("unterminated {quote} in the schema")
}

/// How a table's SQL uses a string literal with a column.
#[derive(Debug, PartialEq)]
enum Use {
    /// `CHECK (<column> IN (...))`: the column's whole domain.
    Domain(Vec<String>),
    /// An `IN` list within a larger expression.
    Listed(Vec<String>),
    /// `<column> = '...'` (or `<>`, `!=`, `==`).
    Compared(String),
    /// The column's `DEFAULT '...'`.
    Default(String),
}

/// Words that start a table constraint rather than a column definition.
const CONSTRAINTS: [&str; 5] = ["constraint", "check", "unique", "primary", "foreign"];

/// Every use of a string literal with a column in one `CREATE TABLE` statement, in order.
fn uses(sql: &str) -> Vec<(String, Use)> {
    let t = tokens(sql);
    let mut found = Vec::new();
    let mut depth = 0;
    // The column whose definition the scan is in, at the top level of the table's body.
    let mut defining: Option<&str> = None;
    for (i, token) in t.iter().enumerate() {
        match token {
            Token::Other(p) if p == "(" => depth += 1,
            Token::Other(p) if p == ")" => depth -= 1,
            Token::Word(w) if w.eq_ignore_ascii_case("default") => {
                if let (Some(column), Some(Token::Text(text))) = (defining, t.get(i + 1)) {
                    found.push((column.to_string(), Use::Default(text.clone())));
                }
            }
            Token::Word(w) if w.eq_ignore_ascii_case("not") => {} // `NOT IN`: seen from its column
            Token::Word(column) => {
                if depth == 1 && i > 0 && (t[i - 1].is("(") || t[i - 1].is(",")) {
                    let constraint = CONSTRAINTS.iter().any(|k| token.is_word(k));
                    defining = (!constraint).then_some(column.as_str());
                }
                if let Some(found_use) = in_list(&t, i).or_else(|| comparison(&t, i)) {
                    found.push((column.clone(), found_use));
                }
            }
            _ => {}
        }
    }
    found
}

/// `<column> [NOT] IN ('a', ...)` with the column at `i`: a domain when it is a whole CHECK.
fn in_list(t: &[Token], i: usize) -> Option<Use> {
    let not = usize::from(t.get(i + 1)?.is_word("not"));
    if !(t.get(i + 1 + not)?.is_word("in") && t.get(i + 2 + not)?.is("(")) {
        return None;
    }
    let (list, close) = text_list(t, i + 3 + not)?;
    let whole_check = not == 0
        && i >= 2
        && t[i - 2].is_word("check")
        && t[i - 1].is("(")
        && t.get(close + 1).is_some_and(|n| n.is(")"));
    Some(if whole_check {
        Use::Domain(list)
    } else {
        Use::Listed(list)
    })
}

/// `<column> = '...'` (or `==`, `<>`, `!=`) with the column at `i`.
fn comparison(t: &[Token], i: usize) -> Option<Use> {
    let operator = t.get(i + 1)?;
    match t.get(i + 2)? {
        Token::Text(text) if ["=", "==", "<>", "!="].iter().any(|o| operator.is(o)) => {
            Some(Use::Compared(text.clone()))
        }
        _ => None,
    }
}

/// The string literals of an `IN` list whose first item starts at `start`, and the index of its
/// closing parenthesis; None for a list of something else (numbers, a subquery).
fn text_list(t: &[Token], start: usize) -> Option<(Vec<String>, usize)> {
    let mut list = Vec::new();
    let mut i = start;
    loop {
        match t.get(i)? {
            Token::Text(text) => list.push(text.clone()),
            _ if list.is_empty() => return None,
            other => panic!("an IN list mixes strings with {other:?}"),
        }
        match t.get(i + 1)? {
            close if close.is(")") => return Some((list, i + 1)),
            comma if comma.is(",") => i += 2,
            other => panic!("unexpected {other:?} in an IN list"),
        }
    }
}

/// What is wrong with a table's uses of string literals, against the enum columns.
fn problems(
    table: &str,
    uses: &[(String, Use)],
    enums: &BTreeMap<(&'static str, &'static str), Vec<&'static str>>,
    domains_seen: &mut BTreeSet<(String, String)>,
) -> Vec<String> {
    let mut problems = Vec::new();
    for (column, found) in uses {
        let spellings = enums.get(&(table, column.as_str()));
        let unknown = |text: &String| spellings.is_some_and(|s| !s.contains(&text.as_str()));
        match (found, spellings) {
            (Use::Domain(list), Some(spellings)) => {
                domains_seen.insert((table.to_string(), column.clone()));
                let listed: BTreeSet<&str> = list.iter().map(String::as_str).collect();
                let rust: BTreeSet<&str> = spellings.iter().copied().collect();
                if listed != rust || listed.len() != list.len() {
                    problems.push(format!(
                        "{table}.{column}: the CHECK lists {list:?}, the Rust enum {spellings:?}"
                    ));
                }
            }
            (Use::Domain(list) | Use::Listed(list), None) => problems.push(format!(
                "{table}.{column}: IN {list:?} on a column enum_columns() maps to no Rust enum"
            )),
            (Use::Listed(list), Some(_)) => {
                for text in list.iter().filter(|t| unknown(t)) {
                    problems.push(format!(
                        "{table}.{column}: {text:?} in an IN list is no variant"
                    ));
                }
            }
            (Use::Compared(text) | Use::Default(text), _) if unknown(text) => {
                problems.push(format!("{table}.{column}: {text:?} is no variant"));
            }
            (Use::Compared(_) | Use::Default(_), _) => {}
        }
    }
    problems
}

/// What is wrong with a schema, given as each table's `CREATE TABLE` statement.
fn schema_problems(tables: &[(String, String)]) -> Vec<String> {
    let enums = enum_columns();
    let mut domains_seen = BTreeSet::new();
    let mut all_problems = Vec::new();
    for (table, sql) in tables {
        all_problems.extend(problems(table, &uses(sql), &enums, &mut domains_seen));
    }
    for (table, column) in enums.keys() {
        if !domains_seen.contains(&(table.to_string(), column.to_string())) {
            all_problems.push(format!(
                "{table}.{column}: mapped to a Rust enum, but the schema has no CHECK ({column} IN (...))"
            ));
        }
    }
    all_problems
}

#[tokio::test]
async fn sqlite_check_lists_equal_the_rust_enums() {
    let mut conn = super::in_memory().await;
    let tables: Vec<(String, String)> = sqlx::query_as(
        "SELECT name, sql FROM sqlite_schema WHERE type = $1
           AND name NOT LIKE 'sqlite_%' AND name NOT LIKE '_sqlx%' ORDER BY name",
    )
    .bind("table")
    .fetch_all(&mut conn)
    .await
    .unwrap();
    let problems = schema_problems(&tables);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// The PostgreSQL schema is checked from its migrations' text, which create each table
/// whole (a later migration that alters a table must keep to the same lists).
#[test]
fn postgres_check_lists_equal_the_rust_enums() {
    let mut tables = Vec::new();
    for migration in POSTGRES_MIGRATIONS.iter() {
        let sql = migration.sql.as_str();
        for (start, _) in sql.match_indices("CREATE TABLE ") {
            let rest = &sql[start..];
            let name = rest["CREATE TABLE ".len()..]
                .split_whitespace()
                .next()
                .expect("a table name");
            let end = rest
                .find("\n);")
                .expect("a table ends with ');' on its own line");
            tables.push((name.to_string(), rest[..end + 2].to_string()));
        }
    }
    assert_eq!(tables.len(), 9, "found the tables: {tables:?}");
    let problems = schema_problems(&tables);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn uses_are_found_across_line_breaks_and_comments() {
    let sql = "CREATE TABLE t (
        id INTEGER PRIMARY KEY, -- a comment with 'quotes'; and a semicolon
        state TEXT NOT NULL DEFAULT 'on'
            CHECK (
                state
                IN ( 'on' ,
                     'off', 'it''s' )
            ),
        /* CHECK (ignored IN ('x')) */
        flag INTEGER CHECK (flag IN (0, 1)),
        CHECK ((state = 'on') = (flag = 1) AND (state <> 'off' OR state NOT IN ('on')))
    ) STRICT";
    let text = |s: &str| s.to_string();
    assert_eq!(
        uses(sql),
        vec![
            (text("state"), Use::Default(text("on"))),
            (
                text("state"),
                Use::Domain(vec![text("on"), text("off"), text("it's")])
            ),
            (text("state"), Use::Compared(text("on"))),
            (text("state"), Use::Compared(text("off"))),
            (text("state"), Use::Listed(vec![text("on")])),
        ]
    );
}
