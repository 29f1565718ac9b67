#include "algos/value_loss.h"

#include <algorithm>

namespace codelevel {

void ValueLoss::resize(const ValueFunction& vf, int batch) {
  ws_.resize(vf.net(), batch);
  targets_.resize(batch);
  old_values_.resize(batch);
  not_done_.resize(batch);
  d_values_.resize(1, batch);
}

ValueLossResult ValueLoss::evaluate(const ValueFunction& vf, const Eigen::Ref<const Matrix>& obs,
                                    const Eigen::Ref<const Vector>& targets,
                                    const Eigen::Ref<const Vector>& old_values,
                                    const Eigen::Ref<const Vector>& not_done,
                                    Eigen::Ref<Vector> grad) {
  resize(vf, static_cast<int>(obs.cols()));
  ws_.input() = obs;
  targets_ = targets;
  old_values_ = old_values;
  not_done_ = not_done;
  return compute(vf, grad.data());
}

ValueLossResult ValueLoss::evaluate(const ValueFunction& vf, const Eigen::Ref<const Matrix>& obs,
                                    const Eigen::Ref<const Vector>& targets,
                                    const Eigen::Ref<const Vector>& old_values,
                                    const Eigen::Ref<const Vector>& not_done,
                                    std::span<const int> indices, Eigen::Ref<Vector> grad) {
  const int b = static_cast<int>(indices.size());
  resize(vf, b);
  // The networks read the minibatch's observation columns in place (no gathered copy).
  ws_.set_input_columns(obs, indices);
  for (int i = 0; i < b; ++i) {
    const int k = indices[i];
    targets_(i) = targets(k);
    old_values_(i) = old_values(k);
    not_done_(i) = not_done(k);
  }
  return compute(vf, grad.data());
}

ValueLossResult ValueLoss::loss_only(const ValueFunction& vf, const Eigen::Ref<const Matrix>& obs,
                                     const Eigen::Ref<const Vector>& targets,
                                     const Eigen::Ref<const Vector>& old_values,
                                     const Eigen::Ref<const Vector>& not_done) {
  resize(vf, static_cast<int>(obs.cols()));
  ws_.input() = obs;
  targets_ = targets;
  old_values_ = old_values;
  not_done_ = not_done;
  return compute(vf, nullptr);
}

ValueLossResult ValueLoss::compute(const ValueFunction& vf, Real* grad) {
  vf.forward(ws_);
  const Eigen::Index b = targets_.size();
  const auto& v = ws_.output();
  int kept = 0;
  for (Eigen::Index i = 0; i < b; ++i) kept += not_done_(i) != 0 ? 1 : 0;
  ValueLossResult res;
  res.num_kept = kept;
  const Real inv_k = kept > 0 ? Real(1) / static_cast<Real>(kept) : Real(0);
  Real sum = 0;
  for (Eigen::Index i = 0; i < b; ++i) {
    if (not_done_(i) == 0) {
      d_values_(0, i) = 0;
      continue;
    }
    const Real vi = v(0, i), vt = targets_(i), vo = old_values_(i);
    const Real res_unclipped = vi - vt;
    Real sq = res_unclipped * res_unclipped;
    Real dv = Real(2) * res_unclipped;
    if (config_.clip) {
      const Real diff = vi - vo;
      const Real vclip = vo + std::clamp(diff, -config_.clip_eps, config_.clip_eps);
      const Real res_clipped = vclip - vt;
      const Real sq_clipped = res_clipped * res_clipped;
      const bool clipped_wins = config_.signed_max ? res_clipped > res_unclipped : sq_clipped > sq;
      if (clipped_wins) {
        // Clipped branch wins; its derivative is zero when the clamp is active.
        const bool clamp_active = diff < -config_.clip_eps || diff > config_.clip_eps;
        dv = clamp_active ? Real(0) : Real(2) * res_clipped;
        sq = sq_clipped;
      }
    }
    sum += sq;
    d_values_(0, i) = dv * inv_k;
  }
  res.loss = sum * inv_k;
  if (grad != nullptr) vf.net().backward(vf.params().data(), d_values_, ws_, grad);
  return res;
}

}  // namespace codelevel
