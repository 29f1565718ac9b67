#include "report/contrast_family.h"

#include <cmath>

#include "stats/multiple_testing.h"
#include "stats/power.h"

namespace codelevel::report {
namespace {

// The detected power of every detectable difference here (the registration's 80%).
constexpr double kPower = 0.8;

// The contrast of `algo` on `env`, or nullptr if `contrasts` has none.
const GridContrast* find_contrast(const std::vector<GridContrast>& contrasts,
                                  const std::string& algo, const std::string& env) {
  for (const GridContrast& c : contrasts) {
    if (c.algo == algo && c.env == env) return &c;
  }
  return nullptr;
}

// An arm of `algo` at one level (its replicates from .. from + agents - 1) and its tested scores.
FamilyArm tested_arm(const GridContrast* c, const std::string& algo, bool other, int from,
                     int agents, std::vector<double>& scores) {
  scores.clear();
  if (c != nullptr) scores = tested_scores(other ? c->other : c->baseline, from, from + agents);
  return {algo, other, from, agents, static_cast<int>(scores.size())};
}

// The arm of `agents` new agents with the sd of `like` (df agents - 1), and mean 0.
stats::ArmSummary planned_arm(std::span<const double> like, int agents) {
  const stats::ArmSummary s = stats::arm_from_sample(like);
  const double variance = s.se2 * s.n;
  return {0.0, variance / agents, agents - 1.0, agents};
}

}  // namespace

FourArmWelch four_arm_welch(std::span<const double> a_other, std::span<const double> b_other,
                            std::span<const double> a_base, std::span<const double> b_base,
                            double confidence, double alpha) {
  const stats::ArmSummary other =
      stats::contrast_arm(stats::arm_from_sample(a_other), stats::arm_from_sample(b_other));
  const stats::ArmSummary base =
      stats::contrast_arm(stats::arm_from_sample(a_base), stats::arm_from_sample(b_base));
  const stats::WelchPower at_confidence = stats::welch_power(other, base, 1.0 - confidence);
  FourArmWelch w;
  w.estimate = at_confidence.diff;
  w.lo = at_confidence.ci_lo;
  w.hi = at_confidence.ci_hi;
  w.confidence = confidence;
  w.se = at_confidence.se;
  w.df = at_confidence.df;
  w.p = at_confidence.p_value;
  w.min_detectable = stats::min_detectable_at(w.se, w.df, alpha, kPower);
  return w;
}

void adjust_family(ContrastFamily& family) {
  std::vector<double> p;
  for (const FamilyTest& t : family.tests) p.push_back(t.p);
  const std::vector<double> holm = stats::holm_adjusted(p);
  for (std::size_t i = 0; i < family.tests.size(); ++i) {
    family.tests[i].holm_p = holm[i];
    family.tests[i].differs = holm[i] < family.alpha;
  }
}

ContrastFamily contrast_family(const std::vector<GridContrast>& contrasts,
                               const ContrastTestDeclaration& test,
                               const ContrastFamilyDeclaration& declared, double confidence) {
  ContrastFamily f{declared.label, declared.env, declared.alpha, confidence, {}};
  const std::string& env = declared.env;
  for (const auto& [a, b] : declared.pairs) {
    FamilyTest t{.a = a, .b = b};
    const GridContrast* ca = find_contrast(contrasts, a, env);
    const GridContrast* cb = find_contrast(contrasts, b, env);
    std::array<std::vector<double>, 4> scores;
    t.arms = {
        tested_arm(ca, a, true, test.other_first(a, env), test.other_agents, scores[0]),
        tested_arm(cb, b, true, test.other_first(b, env), test.other_agents, scores[1]),
        tested_arm(ca, a, false, 0, test.baseline_size(a, env), scores[2]),
        tested_arm(cb, b, false, 0, test.baseline_size(b, env), scores[3]),
    };
    t.tested = true;
    for (const FamilyArm& arm : t.arms) {
      t.tested = t.tested && arm.agents >= 2 && arm.found == arm.agents;
    }
    if (t.tested) {
      t.welch =
          four_arm_welch(scores[0], scores[1], scores[2], scores[3], confidence, declared.alpha);
      t.p = t.welch.p;
    } else if (scores[2].size() >= 2 && scores[3].size() >= 2) {
      const stats::ArmSummary other = stats::contrast_arm(planned_arm(scores[2], t.arms[0].agents),
                                                          planned_arm(scores[3], t.arms[1].agents));
      const stats::ArmSummary base =
          stats::contrast_arm(stats::arm_from_sample(scores[2]), stats::arm_from_sample(scores[3]));
      t.planned_detectable = stats::welch_power(other, base, declared.alpha, kPower).min_detectable;
    }
    f.tests.push_back(std::move(t));
  }
  adjust_family(f);
  return f;
}

std::vector<ContrastFamily> contrast_families(const std::vector<GridContrast>& contrasts,
                                              const ContrastTestDeclaration& test,
                                              double confidence) {
  std::vector<ContrastFamily> out;
  for (const ContrastFamilyDeclaration& d : test.families) {
    out.push_back(contrast_family(contrasts, test, d, confidence));
  }
  return out;
}

}  // namespace codelevel::report
