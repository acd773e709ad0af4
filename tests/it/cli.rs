//! Golden-file cases of every binary: `tests/cmd/*.toml` with their stdin/stdout/stderr.
//! Regenerate expected outputs with `TRYCMD=overwrite cargo test --test cli`, then
//! read the diff: a golden file is only right if its numbers are.

#[test]
fn cli_cases() {
    trycmd::TestCases::new().case("tests/cmd/*.toml");
}
