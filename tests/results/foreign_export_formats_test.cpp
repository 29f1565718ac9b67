// TensorBoard and W&B CSV exports (results/tensorboard_csv.h, results/wandb_export.h) read as
// per-episode returns, refused where a file holds something else (another tag, a bucket mean,
// W&B's own Step), and the formats not read (TensorBoard event files, evaluations.npz) named with
// the list of those read.
#include <gtest/gtest.h>

#include <string>

#include "../harness/harness_test_util.h"
#include "results/foreign_runs.h"

namespace codelevel::results {
namespace {

using codelevel::harness::testing::input_error_of;
using codelevel::harness::testing::TempDir;
using codelevel::harness::testing::write_file;

TEST(ForeignExportFormats, TensorboardCsvRowsAreEpisodesAtTheirStep) {
  TempDir dir;
  const std::string path = dir / "run-Hopper-v4__ppo__1-tag-charts_episodic_return.csv";
  write_file(path, "Wall time,Step,Value\r\n1700000000.5,64,12.5\r\n1700000001.25,300,40.75\r\n");
  const auto logs = read_foreign_logs(ForeignFormat::tensorboard, path);
  ASSERT_EQ(logs.size(), 1u);
  ASSERT_EQ(logs[0].episodes.size(), 2u);
  EXPECT_EQ(logs[0].episodes[1].end_step, 300);
  EXPECT_EQ(logs[0].episodes[1].ret, 40.75);
  EXPECT_EQ(logs[0].episodes[1].length, 0);

  const std::string mean = dir / "run-x-tag-rollout_ep_rew_mean.csv";
  write_file(mean, "Wall time,Step,Value\n1,2048,10\n");
  EXPECT_NE(input_error_of([&] { read_foreign_logs(ForeignFormat::tensorboard, mean); })
                .find("its tag 'rollout_ep_rew_mean' is not per-episode returns (ep_rew_mean is "
                      "a mean over the last 100 episodes"),
            std::string::npos);
  write_file(dir / "back.csv", "Wall time,Step,Value\n1,300,1\n2,200,1\n");
  EXPECT_NE(input_error_of([&] {
              read_foreign_logs(ForeignFormat::tensorboard, dir / "back.csv");
            }).find("back.csv:3: Step 200 is below the 300 of an earlier row"),
            std::string::npos);

  // A sample of exactly 1000 rows converts with a note.
  std::string rows = "Wall time,Step,Value\n";
  for (int i = 1; i <= 1000; ++i) rows += "0," + std::to_string(i) + ",1\n";
  write_file(dir / "sampled.csv", rows);
  ForeignConversion c;
  c.format = ForeignFormat::tensorboard;
  c.files = {dir / "sampled.csv"};
  c.study = "tb";
  c.algo = "ppo";
  c.env = "Hopper-v2";
  c.implementation = "cleanrl";
  c.steps = 1024;
  c.out_dir = dir / "out";
  const ForeignSummary s = convert_foreign_runs(c);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("exactly 1000 rows, TensorBoard's default sample"), std::string::npos);
}

TEST(ForeignExportFormats, WandbPanelExportHasOneAgentPerRun) {
  TempDir dir;
  const std::string a = "Hopper-v4__ppo_continuous_action__1__1652812322";
  const std::string b = "Hopper-v4__ppo_continuous_action__2__1652812400";
  const std::string k = " - charts/episodic_return";
  write_file(dir / "wandb.csv", "\"global_step\",\"" + a + k + "\",\"" + a + k + "__MIN\",\"" + a +
                                    k + "__MAX\",\"" + b + k + "\",\"" + b + k + "__MIN\",\"" + b +
                                    k + "__MAX\"\n" + "100,10.5,10.5,10.5,,,\n" + "250,,,,7,7,7\n" +
                                    "400,30,30,30,8,8,8\n");
  const auto logs = read_foreign_logs(ForeignFormat::wandb, dir / "wandb.csv");
  ASSERT_EQ(logs.size(), 2u);
  EXPECT_NE(logs[0].source.find("[" + a + "]"), std::string::npos);
  ASSERT_EQ(logs[0].episodes.size(), 2u);
  EXPECT_EQ(logs[0].episodes[0].end_step, 100);
  EXPECT_EQ(logs[0].episodes[1].ret, 30.0);
  ASSERT_EQ(logs[1].episodes.size(), 2u);
  EXPECT_EQ(logs[1].episodes[0].end_step, 250);

  // A bucket of several episodes: its MIN and MAX differ from its value.
  write_file(dir / "bucket.csv",
             "global_step,r - charts/episodic_return,r - "
             "charts/episodic_return__MIN,r - charts/episodic_return__MAX\n"
             "100,10,5,15\n");
  EXPECT_NE(input_error_of([&] { read_foreign_logs(ForeignFormat::wandb, dir / "bucket.csv"); })
                .find("bucket.csv:2: run 'r' has r - charts/episodic_return__MIN 5 beside its "
                      "value 10: the panel averaged several episodes into this point"),
            std::string::npos);
  // W&B's own Step counts log calls.
  write_file(dir / "step.csv", "Step,r - charts/episodic_return\n3,10\n");
  EXPECT_NE(input_error_of([&] { read_foreign_logs(ForeignFormat::wandb, dir / "step.csv"); })
                .find("step.csv: its x column is 'Step': W&B's Step counts log calls, not env "
                      "steps"),
            std::string::npos);
  EXPECT_EQ(read_foreign_logs(ForeignFormat::wandb, dir / "step.csv", true)[0].episodes.size(), 1u);
  write_file(dir / "loss.csv", "global_step,r - losses/value_loss\n3,10\n");
  EXPECT_NE(input_error_of([&] {
              read_foreign_logs(ForeignFormat::wandb, dir / "loss.csv");
            }).find("column 'r - losses/value_loss' is not per-episode returns"),
            std::string::npos);
}

TEST(ForeignExportFormats, FormatsNotReadAreNamedWithThoseRead) {
  TempDir dir;
  write_file(dir / "events.out.tfevents.1700000000.host", std::string("\x18\0\0\0", 4));
  const std::string tf = input_error_of([&] {
    read_foreign_logs(ForeignFormat::cleanrl, dir / "events.out.tfevents.1700000000.host");
  });
  EXPECT_NE(tf.find("a TensorBoard event file is not read (export its charts/episodic_return as "
                    "CSV); formats read: monitor (baselines/SB3 monitor.csv), cleanrl"),
            std::string::npos)
      << tf;
  write_file(dir / "evaluations.npz", "PK\x03\x04rest");
  EXPECT_NE(
      input_error_of([&] { read_foreign_logs(ForeignFormat::monitor, dir / "evaluations.npz"); })
          .find("SB3's evaluations.npz (evaluation returns in a NumPy archive) is not read; "
                "formats read:"),
      std::string::npos);
}

}  // namespace
}  // namespace codelevel::results
