-- codelevel result store (SQLite, WAL mode). Format version: meta.format = 'codelevel-store-3'
-- (format 2 lacked runs.cpu_seconds; results/store_format.h reads and upgrades it).
-- A run is identified by run_id = '<config_hash>-<seed>-<numerics_version>'; rerunning a study
-- (or another study with the same cell) reuses finished runs with the same id and never mixes
-- results of a changed configuration or of code that computes other numbers.
CREATE TABLE IF NOT EXISTS meta (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS studies (
  name       TEXT PRIMARY KEY,  -- study name (reference/studies/<name>.toml)
  definition TEXT NOT NULL,     -- the study TOML as run (after command-line overrides)
  created_at TEXT NOT NULL      -- ISO-8601 UTC
);
CREATE TABLE IF NOT EXISTS runs (
  run_id          TEXT PRIMARY KEY,
  study           TEXT NOT NULL,
  cell            TEXT NOT NULL,     -- '<algo>/<env>' plus '/key=value' per grid axis
  replicate       INTEGER NOT NULL,  -- 0-based agent index within the cell
  algo            TEXT NOT NULL,     -- preset name
  env             TEXT NOT NULL,     -- env id
  seed            INTEGER NOT NULL,  -- agent seed (derived from the resolved config and replicate)
  config_hash     TEXT NOT NULL,
  config_toml     TEXT NOT NULL,     -- fully resolved configuration (algos/train_config.h)
  code_version    TEXT NOT NULL,     -- git commit (+precision) of the build that registered it
  numerics_version TEXT NOT NULL,    -- common/numerics_version.h: part of the run's identity
  status          TEXT NOT NULL CHECK (status IN ('pending', 'running', 'finished', 'failed')),
  failure_reason  TEXT,
  host            TEXT,
  started_at      TEXT,
  finished_at     TEXT,
  seconds         REAL,              -- training wall time (s)
  iterations_done INTEGER NOT NULL DEFAULT 0,
  checkpoint      BLOB,              -- Trainer::checkpoint() of the last saved iteration
  cpu_seconds     REAL               -- training CPU time of the agent's thread (s); NULL: not measured
);
CREATE INDEX IF NOT EXISTS runs_by_study ON runs (study, cell, replicate);
CREATE TABLE IF NOT EXISTS iterations (
  run_id             TEXT NOT NULL,
  iteration          INTEGER NOT NULL,  -- 0-based
  env_steps          INTEGER NOT NULL,  -- training env steps so far
  mean_return        REAL NOT NULL,     -- mean true return of episodes finished this iteration; -1 none
  episodes           INTEGER NOT NULL,
  policy_loss        REAL, value_loss REAL, entropy REAL, mean_std REAL,
  policy_lr          REAL, value_lr REAL, kl_bound REAL, trpo_accepted_step INTEGER,
  seconds_rollout    REAL, seconds_gae REAL, seconds_value REAL, seconds_policy REAL,
  PRIMARY KEY (run_id, iteration)
);
CREATE TABLE IF NOT EXISTS diagnostics (
  run_id    TEXT NOT NULL,
  iteration INTEGER NOT NULL,
  batch     TEXT NOT NULL CHECK (batch IN ('train', 'heldout')),
  mean_kl   REAL NOT NULL,  -- mean_i KL(old || new)
  max_kl    REAL NOT NULL,  -- max_i KL(old || new)
  max_ratio REAL NOT NULL,  -- max_i pi_new(a_i|s_i) / pi_sample(a_i|s_i)
  PRIMARY KEY (run_id, iteration, batch)
);
CREATE TABLE IF NOT EXISTS episodes (
  run_id    TEXT NOT NULL,
  idx       INTEGER NOT NULL,  -- completion order within the run, 0-based
  iteration INTEGER NOT NULL,
  length    INTEGER NOT NULL,
  return    REAL NOT NULL,
  truncated INTEGER NOT NULL,
  PRIMARY KEY (run_id, idx)
);
-- Added by the harness: the runs that make up each study's current definition (rewritten when a
-- sweep starts with a changed definition, e.g. other --agents or --steps). Runs of an older
-- definition stay in `runs` but are not listed here; reports select a study's runs through it.
CREATE TABLE IF NOT EXISTS study_runs (
  study     TEXT NOT NULL,
  run_id    TEXT NOT NULL,
  cell      TEXT NOT NULL,
  replicate INTEGER NOT NULL,
  PRIMARY KEY (study, run_id)
);
