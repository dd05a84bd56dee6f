//! `--shard`: a fixed `K/N`, or `auto` / `auto/N` taken from the scheduler's
//! environment (a Slurm job array or a Kubernetes indexed job).
//!
//! [`resolve_shard`] is pure: it reads the environment through a lookup closure, so
//! every branch is tested without touching the process environment.
//!
//! ## The rules
//! Shards are 1-based: shard K of N runs every N-th cell from the K-th.
//!
//! - `K/N`: that shard, 1 ≤ K ≤ N ≤ 1 000 000.
//! - `auto` in a Slurm array (`SLURM_ARRAY_TASK_ID` set): K = `SLURM_ARRAY_TASK_ID` −
//!   `SLURM_ARRAY_TASK_MIN` + 1 (MIN taken as 0 when unset) and N =
//!   `SLURM_ARRAY_TASK_COUNT`; the array must be contiguous with step 1 (when
//!   `SLURM_ARRAY_TASK_MAX` is set, MAX − MIN + 1 must equal COUNT). So `--array=1-4`
//!   and `--array=0-3` both give the shards 1/4 … 4/4. Only right for the first
//!   submission of the whole array: a task resubmitted alone (`sbatch --array=2`) sees
//!   COUNT = 1 and MIN = 2, so use `auto/N` in scripts.
//! - `auto/N` in a Slurm array: N as given, K = `SLURM_ARRAY_TASK_ID`: the array is
//!   submitted 1-based (`--array=1-N`, or any subset of 1..N to rerun tasks), and an
//!   array holding task 0 (`SLURM_ARRAY_TASK_MIN` = 0) or tasks beyond N
//!   (`SLURM_ARRAY_TASK_MAX` > N) is refused. This is what `deploy/slurm/` uses.
//! - `auto` or `auto/N` in a Kubernetes indexed job (`JOB_COMPLETION_INDEX` set, and
//!   no `SLURM_ARRAY_TASK_ID`): K = `JOB_COMPLETION_INDEX` + 1 (the index is 0-based);
//!   N from `auto/N`, else from `ROLLRISK_SHARD_COUNT` (the manifest sets it to the
//!   job's `completions`).
//! - Slurm's variables win when both schedulers' are set. Neither set, a value that is
//!   not an integer, or a shard out of range: an error naming the variable and the
//!   allowed range (the binary exits with 2).

use std::fmt;

/// The largest number of shards.
pub const MAX_SHARDS: u64 = 1_000_000;

/// The variable a Kubernetes manifest sets to the number of shards (the job's
/// `completions`) for `--shard auto`.
pub const SHARD_COUNT_VAR: &str = "ROLLRISK_SHARD_COUNT";

/// Why `--shard` could not be resolved: one line, naming the value or the variable and
/// the allowed range.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ShardError(pub String);

impl fmt::Display for ShardError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ShardError {}

/// The shard `(K, N)` (1-based K) that `--shard text` means, reading the scheduler's
/// variables through `env` (`|name| std::env::var(name).ok()` in the binary). See the
/// module docs for the rules.
///
/// # Errors
/// [`ShardError`] for a malformed `text`, for `auto` without a scheduler's variables,
/// and for a variable that is not an integer or gives a shard out of range.
pub fn resolve_shard(
    text: &str,
    env: impl Fn(&str) -> Option<String>,
) -> Result<(u64, u64), ShardError> {
    let text = text.trim();
    let Some(rest) = text.strip_prefix("auto") else {
        return fixed(text);
    };
    let count = match rest.strip_prefix('/') {
        None if rest.is_empty() => None,
        Some(n) => match n.trim().parse::<u64>() {
            Ok(n) if (1..=MAX_SHARDS).contains(&n) => Some(n),
            _ => return Err(malformed(text)),
        },
        None => return Err(malformed(text)),
    };
    let spec = count.map_or_else(|| "auto".to_string(), |n| format!("auto/{n}"));
    let get = |name: &str| env(name).map(|v| v.trim().to_string());
    if let Some(id) = get("SLURM_ARRAY_TASK_ID") {
        return slurm(&spec, count, &id, &get);
    }
    if let Some(index) = get("JOB_COMPLETION_INDEX") {
        return kubernetes(&spec, count, &index, &get);
    }
    let hint = if get("SLURM_JOB_ID").is_some() {
        " (SLURM_JOB_ID is set: this Slurm job is not an array; submit it with sbatch --array=1-N)"
    } else {
        ""
    };
    Err(ShardError(format!(
        "--shard {spec}: neither SLURM_ARRAY_TASK_ID (a Slurm job array) nor JOB_COMPLETION_INDEX (a Kubernetes indexed job) is set{hint}; outside a scheduler give --shard K/N"
    )))
}

/// The message for a `--shard` value that is neither `K/N` nor `auto[/N]`.
fn malformed(text: &str) -> ShardError {
    ShardError(format!(
        "--shard {text}: must be K/N with 1 ≤ K ≤ N ≤ {MAX_SHARDS}, auto, or auto/N with 1 ≤ N ≤ {MAX_SHARDS}"
    ))
}

/// `K/N` with 1 ≤ K ≤ N ≤ [`MAX_SHARDS`].
fn fixed(text: &str) -> Result<(u64, u64), ShardError> {
    let parsed = text.split_once('/').and_then(|(k, n)| {
        let (k, n): (u64, u64) = (k.trim().parse().ok()?, n.trim().parse().ok()?);
        (1 <= k && k <= n && n <= MAX_SHARDS).then_some((k, n))
    });
    parsed.ok_or_else(|| malformed(text))
}

/// The integer value `value` of the variable `name`, which must lie in `[lo, hi]`.
fn integer(spec: &str, name: &str, value: &str, lo: u64, hi: u64) -> Result<u64, ShardError> {
    match value.parse::<u64>() {
        Ok(v) if (lo..=hi).contains(&v) => Ok(v),
        _ if hi == u64::MAX => Err(ShardError(format!(
            "--shard {spec}: {name} = \"{value}\": must be an integer ≥ {lo}"
        ))),
        _ => Err(ShardError(format!(
            "--shard {spec}: {name} = \"{value}\": must be an integer in [{lo}, {hi}]"
        ))),
    }
}

/// A Slurm array task: see the module docs.
fn slurm(
    spec: &str,
    count: Option<u64>,
    id: &str,
    get: &impl Fn(&str) -> Option<String>,
) -> Result<(u64, u64), ShardError> {
    let var = |name: &str, lo: u64, hi: u64| {
        get(name)
            .map(|v| integer(spec, name, &v, lo, hi))
            .transpose()
    };
    if let Some(n) = count {
        // 1-based array: K is the task id.
        if let Some(min) = var("SLURM_ARRAY_TASK_MIN", 0, u64::MAX)?
            && min == 0
        {
            return Err(ShardError(format!(
                "--shard {spec}: SLURM_ARRAY_TASK_MIN = 0: with auto/N the array is 1-based; submit it with sbatch --array=1-{n} (or a subset of 1-{n})"
            )));
        }
        if let Some(max) = var("SLURM_ARRAY_TASK_MAX", 0, u64::MAX)?
            && max > n
        {
            return Err(ShardError(format!(
                "--shard {spec}: SLURM_ARRAY_TASK_MAX = {max}: must be in [1, {n}]; submit the array with sbatch --array=1-{n} (or a subset of 1-{n})"
            )));
        }
        let k = integer(spec, "SLURM_ARRAY_TASK_ID", id, 1, n)?;
        return Ok((k, n));
    }
    let Some(n) = var("SLURM_ARRAY_TASK_COUNT", 1, MAX_SHARDS)? else {
        return Err(ShardError(format!(
            "--shard {spec}: SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not: give the count with --shard auto/N"
        )));
    };
    let id_value = integer(spec, "SLURM_ARRAY_TASK_ID", id, 0, u64::MAX)?;
    let min = var("SLURM_ARRAY_TASK_MIN", 0, id_value)?.unwrap_or(0);
    if let Some(max) = var("SLURM_ARRAY_TASK_MAX", min, u64::MAX)?
        && max - min + 1 != n
    {
        return Err(ShardError(format!(
            "--shard {spec}: the array {min}-{max} has SLURM_ARRAY_TASK_COUNT = {n} tasks, not {}: it is not contiguous with step 1; use --shard auto/N with sbatch --array=1-N",
            max - min + 1
        )));
    }
    let k = id_value - min + 1;
    if k > n {
        return Err(ShardError(format!(
            "--shard {spec}: SLURM_ARRAY_TASK_ID = {id_value}: must be in [{min}, {}] (SLURM_ARRAY_TASK_MIN = {min}, SLURM_ARRAY_TASK_COUNT = {n})",
            min + n - 1
        )));
    }
    Ok((k, n))
}

/// A Kubernetes indexed-job pod: see the module docs.
fn kubernetes(
    spec: &str,
    count: Option<u64>,
    index: &str,
    get: &impl Fn(&str) -> Option<String>,
) -> Result<(u64, u64), ShardError> {
    let n = match count {
        Some(n) => n,
        None => match get(SHARD_COUNT_VAR) {
            Some(v) => integer(spec, SHARD_COUNT_VAR, &v, 1, MAX_SHARDS)?,
            None => {
                return Err(ShardError(format!(
                    "--shard {spec}: JOB_COMPLETION_INDEX is set but the number of shards is not: give it with --shard auto/N or set {SHARD_COUNT_VAR} to the job's completions"
                )));
            }
        },
    };
    let index = integer(spec, "JOB_COMPLETION_INDEX", index, 0, n - 1)?;
    Ok((index + 1, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `resolve_shard` with the environment `vars`.
    fn resolve(text: &str, vars: &[(&str, &str)]) -> Result<(u64, u64), ShardError> {
        resolve_shard(text, |name| {
            vars.iter()
                .find(|(k, _)| *k == name)
                .map(|(_, v)| (*v).to_string())
        })
    }

    /// The error of `resolve`, which must contain every one of `parts`.
    fn refused(text: &str, vars: &[(&str, &str)], parts: &[&str]) {
        let result = resolve(text, vars);
        assert!(
            result.is_err(),
            "--shard {text} with {vars:?}: resolved to {result:?}, expected an error"
        );
        if let Err(e) = result {
            let msg = e.to_string();
            assert!(!msg.contains('\n'), "one line: {msg}");
            for p in parts {
                assert!(msg.contains(p), "{msg:?} should contain {p:?}");
            }
        }
    }

    const SLURM_1_4: [(&str, &str); 3] = [
        ("SLURM_ARRAY_TASK_COUNT", "4"),
        ("SLURM_ARRAY_TASK_MIN", "1"),
        ("SLURM_ARRAY_TASK_MAX", "4"),
    ];

    fn with<'a>(
        base: &[(&'a str, &'a str)],
        extra: &[(&'a str, &'a str)],
    ) -> Vec<(&'a str, &'a str)> {
        base.iter().chain(extra).copied().collect()
    }

    #[test]
    fn fixed_k_of_n_ignores_the_environment() {
        assert_eq!(resolve("2/5", &[]), Ok((2, 5)));
        assert_eq!(resolve(" 1 / 1 ", &[]), Ok((1, 1)));
        let env = with(&SLURM_1_4, &[("SLURM_ARRAY_TASK_ID", "3")]);
        assert_eq!(resolve("2/5", &env), Ok((2, 5)));
        assert_eq!(resolve("1000000/1000000", &[]), Ok((1_000_000, 1_000_000)));
    }

    #[test]
    fn malformed_values_are_refused() {
        for bad in [
            "3/2",
            "0/2",
            "2",
            "a/b",
            "",
            "1/1000001",
            "auto/0",
            "auto/",
            "auto/x",
            "autox",
            "auto4",
            "auto/1000001",
            "auto/-1",
            "-1/2",
        ] {
            refused(
                bad,
                &[],
                &[&format!("--shard {}", bad.trim()), "K/N", "auto/N"],
            );
        }
    }

    #[test]
    fn slurm_auto_one_based_array() {
        for id in 1..=4_u64 {
            let id_s = id.to_string();
            let env = with(&SLURM_1_4, &[("SLURM_ARRAY_TASK_ID", &id_s)]);
            assert_eq!(resolve("auto", &env), Ok((id, 4)));
        }
    }

    #[test]
    fn slurm_auto_zero_based_and_offset_arrays() {
        let zero = [
            ("SLURM_ARRAY_TASK_ID", "0"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
            ("SLURM_ARRAY_TASK_MIN", "0"),
            ("SLURM_ARRAY_TASK_MAX", "2"),
        ];
        assert_eq!(resolve("auto", &zero), Ok((1, 3)));
        let offset = [
            ("SLURM_ARRAY_TASK_ID", "12"),
            ("SLURM_ARRAY_TASK_COUNT", "5"),
            ("SLURM_ARRAY_TASK_MIN", "10"),
            ("SLURM_ARRAY_TASK_MAX", "14"),
        ];
        assert_eq!(resolve("auto", &offset), Ok((3, 5)));
        // Without MIN the array is taken to start at 0 (and without MAX not checked).
        let no_min = [
            ("SLURM_ARRAY_TASK_ID", "2"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
        ];
        assert_eq!(resolve("auto", &no_min), Ok((3, 3)));
    }

    #[test]
    fn slurm_auto_refusals() {
        // No count.
        refused(
            "auto",
            &[("SLURM_ARRAY_TASK_ID", "2")],
            &["SLURM_ARRAY_TASK_COUNT", "auto/N"],
        );
        // Not integers.
        refused(
            "auto",
            &with(&SLURM_1_4, &[("SLURM_ARRAY_TASK_ID", "two")]),
            &["SLURM_ARRAY_TASK_ID = \"two\"", "integer"],
        );
        refused(
            "auto",
            &[
                ("SLURM_ARRAY_TASK_ID", "1"),
                ("SLURM_ARRAY_TASK_COUNT", "0"),
            ],
            &["SLURM_ARRAY_TASK_COUNT = \"0\"", "[1, 1000000]"],
        );
        // MIN above the id.
        refused(
            "auto",
            &[
                ("SLURM_ARRAY_TASK_ID", "1"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
                ("SLURM_ARRAY_TASK_MIN", "2"),
            ],
            &["SLURM_ARRAY_TASK_MIN = \"2\"", "[0, 1]"],
        );
        // A strided array: 0-6:2 has 4 tasks over 0..6.
        refused(
            "auto",
            &[
                ("SLURM_ARRAY_TASK_ID", "2"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
                ("SLURM_ARRAY_TASK_MIN", "0"),
                ("SLURM_ARRAY_TASK_MAX", "6"),
            ],
            &["not contiguous", "auto/N"],
        );
        // Without MAX the id beyond MIN + COUNT − 1 is still caught.
        refused(
            "auto",
            &[
                ("SLURM_ARRAY_TASK_ID", "6"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
                ("SLURM_ARRAY_TASK_MIN", "0"),
            ],
            &["SLURM_ARRAY_TASK_ID = 6", "[0, 3]"],
        );
    }

    /// The resubmitted task: `sbatch --array=2` sees COUNT 1 and MIN 2; `auto/N` still
    /// gives shard 2 of N.
    #[test]
    fn slurm_auto_n_resubmitted_task() {
        let alone = [
            ("SLURM_ARRAY_TASK_ID", "2"),
            ("SLURM_ARRAY_TASK_COUNT", "1"),
            ("SLURM_ARRAY_TASK_MIN", "2"),
            ("SLURM_ARRAY_TASK_MAX", "2"),
        ];
        assert_eq!(resolve("auto/4", &alone), Ok((2, 4)));
        // Plain auto would take it for the whole study: 1 of 1.
        assert_eq!(resolve("auto", &alone), Ok((1, 1)));
        for id in 1..=4_u64 {
            let id_s = id.to_string();
            let env = with(&SLURM_1_4, &[("SLURM_ARRAY_TASK_ID", &id_s)]);
            assert_eq!(resolve("auto/4", &env), Ok((id, 4)));
        }
        // N overrides the environment's count; a subset 1,3 of 1..4.
        let subset = [
            ("SLURM_ARRAY_TASK_ID", "3"),
            ("SLURM_ARRAY_TASK_COUNT", "2"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_MAX", "3"),
        ];
        assert_eq!(resolve("auto/4", &subset), Ok((3, 4)));
        // Only the id is needed.
        assert_eq!(
            resolve("auto/4", &[("SLURM_ARRAY_TASK_ID", "4")]),
            Ok((4, 4))
        );
    }

    #[test]
    fn slurm_auto_n_refusals() {
        refused(
            "auto/4",
            &[
                ("SLURM_ARRAY_TASK_ID", "0"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
                ("SLURM_ARRAY_TASK_MIN", "0"),
                ("SLURM_ARRAY_TASK_MAX", "3"),
            ],
            &["--shard auto/4", "SLURM_ARRAY_TASK_MIN = 0", "--array=1-4"],
        );
        // Task 1 of a 0-based array is refused too: the whole array is wrong.
        refused(
            "auto/4",
            &[("SLURM_ARRAY_TASK_ID", "1"), ("SLURM_ARRAY_TASK_MIN", "0")],
            &["SLURM_ARRAY_TASK_MIN = 0"],
        );
        refused(
            "auto/4",
            &[
                ("SLURM_ARRAY_TASK_ID", "2"),
                ("SLURM_ARRAY_TASK_MIN", "1"),
                ("SLURM_ARRAY_TASK_MAX", "8"),
            ],
            &["SLURM_ARRAY_TASK_MAX = 8", "[1, 4]"],
        );
        refused(
            "auto/4",
            &[("SLURM_ARRAY_TASK_ID", "5")],
            &["SLURM_ARRAY_TASK_ID = \"5\"", "[1, 4]"],
        );
        refused(
            "auto/4",
            &[("SLURM_ARRAY_TASK_ID", "0")],
            &["SLURM_ARRAY_TASK_ID = \"0\"", "[1, 4]"],
        );
        refused(
            "auto/4",
            &[("SLURM_ARRAY_TASK_ID", "1"), ("SLURM_ARRAY_TASK_MIN", "x")],
            &["SLURM_ARRAY_TASK_MIN = \"x\"", "integer"],
        );
    }

    #[test]
    fn kubernetes_indexed_job() {
        assert_eq!(
            resolve("auto/3", &[("JOB_COMPLETION_INDEX", "0")]),
            Ok((1, 3))
        );
        assert_eq!(
            resolve("auto/3", &[("JOB_COMPLETION_INDEX", "2")]),
            Ok((3, 3))
        );
        let counted = [("JOB_COMPLETION_INDEX", "1"), (SHARD_COUNT_VAR, "5")];
        assert_eq!(resolve("auto", &counted), Ok((2, 5)));
        // auto/N overrides the variable.
        assert_eq!(resolve("auto/2", &counted), Ok((2, 2)));
        // Slurm wins when both are set.
        let both = with(
            &SLURM_1_4,
            &[("SLURM_ARRAY_TASK_ID", "4"), ("JOB_COMPLETION_INDEX", "0")],
        );
        assert_eq!(resolve("auto", &both), Ok((4, 4)));
    }

    #[test]
    fn kubernetes_refusals() {
        refused(
            "auto",
            &[("JOB_COMPLETION_INDEX", "1")],
            &["JOB_COMPLETION_INDEX", "auto/N", SHARD_COUNT_VAR],
        );
        refused(
            "auto/3",
            &[("JOB_COMPLETION_INDEX", "3")],
            &["JOB_COMPLETION_INDEX = \"3\"", "[0, 2]"],
        );
        refused(
            "auto",
            &[("JOB_COMPLETION_INDEX", "0"), (SHARD_COUNT_VAR, "0")],
            &["ROLLRISK_SHARD_COUNT = \"0\"", "[1, 1000000]"],
        );
        refused(
            "auto/3",
            &[("JOB_COMPLETION_INDEX", "-1")],
            &["JOB_COMPLETION_INDEX = \"-1\"", "[0, 2]"],
        );
    }

    #[test]
    fn no_scheduler_is_refused() {
        refused(
            "auto",
            &[],
            &[
                "--shard auto",
                "SLURM_ARRAY_TASK_ID",
                "JOB_COMPLETION_INDEX",
                "K/N",
            ],
        );
        refused("auto/4", &[], &["--shard auto/4", "neither"]);
        refused(
            "auto",
            &[("SLURM_JOB_ID", "77")],
            &["not an array", "--array=1-N"],
        );
    }
}
