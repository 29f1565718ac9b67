#include "results/run_update.h"

#include "results/store_connection.h"

namespace codelevel::results {

void Store::update_run(const RunUpdate& u) {
  std::lock_guard lock(*mu_);
  Transaction tx(db_);
  Stmt it(db_,
          "INSERT INTO iterations (run_id, iteration, env_steps, mean_return, episodes, "
          "policy_loss, value_loss, entropy, mean_std, policy_lr, value_lr, kl_bound, "
          "trpo_accepted_step, seconds_rollout, seconds_gae, seconds_value, seconds_policy) "
          "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  Stmt dg(db_,
          "INSERT INTO diagnostics (run_id, iteration, batch, mean_kl, max_kl, max_ratio) "
          "VALUES (?, ?, ?, ?, ?, ?)");
  for (const auto& m : u.iterations) {
    it.reset();
    it.bind(1, u.run_id)
        .bind(2, m.iteration)
        .bind(3, static_cast<std::int64_t>(m.env_steps))
        .bind(4, m.mean_return)
        .bind(5, m.episodes)
        .bind(6, m.policy_loss)
        .bind(7, m.value_loss)
        .bind(8, m.entropy)
        .bind(9, m.mean_std)
        .bind(10, m.policy_lr)
        .bind(11, m.value_lr)
        .bind(12, m.kl_bound)
        .bind(13, m.trpo_accepted_step)
        .bind(14, m.seconds_rollout)
        .bind(15, m.seconds_gae)
        .bind(16, m.seconds_value)
        .bind(17, m.seconds_policy)
        .run();
    if (m.has_diagnostics) {
      const std::pair<const char*, const TrustRegionStats*> batches[] = {
          {"train", &m.diagnostics.train}, {"heldout", &m.diagnostics.heldout}};
      for (const auto& [name, st] : batches) {
        dg.reset();
        dg.bind(1, u.run_id)
            .bind(2, m.iteration)
            .bind(3, std::string(name))
            .bind(4, st->mean_kl)
            .bind(5, st->max_kl)
            .bind(6, st->max_ratio)
            .run();
      }
    }
  }
  Stmt ep(db_,
          "INSERT INTO episodes (run_id, idx, iteration, length, return, truncated) "
          "VALUES (?, ?, ?, ?, ?, ?)");
  for (std::size_t i = 0; i < u.episodes.size(); ++i) {
    const auto& e = u.episodes[i];
    ep.reset();
    ep.bind(1, u.run_id)
        .bind(2, u.first_episode_index + static_cast<int>(i))
        .bind(3, e.iteration)
        .bind(4, e.length)
        .bind(5, e.ret)
        .bind(6, e.truncated ? 1 : 0)
        .run();
  }
  Stmt s(db_,
         "UPDATE runs SET status = ?, failure_reason = ?, checkpoint = ?, iterations_done = ?, "
         "seconds = ?, finished_at = ? WHERE run_id = ?");
  s.bind(1, u.status);
  if (u.status == "failed") {
    s.bind(2, u.failure_reason);
  } else {
    s.bind_null(2);
  }
  if (u.checkpoint) {
    s.bind_blob(3, *u.checkpoint);
  } else {
    s.bind_null(3);
  }
  s.bind(4, u.iterations_done).bind(5, u.seconds);
  if (u.status == "finished" || u.status == "failed") {
    s.bind(6, utc_now());
  } else {
    s.bind_null(6);
  }
  s.bind(7, u.run_id).run();
  tx.commit();
}

}  // namespace codelevel::results
