// The search of sizing (docs/sizing.md "Algorithm"): candidates run in batches on every route,
// a grid, then bisection or refined grids, per value of the swept variable.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "campaign/campaign.hpp"
#include "campaign/job.hpp"
#include "campaign/sizing.hpp"
#include "campaign/sizing_internal.hpp"
#include "campaign/stats.hpp"
#include "io/interrupt.hpp"

namespace iwdsim::campaign {

using namespace sizing_detail;

namespace {

/// The target's statistic of a summary (with ci95, the mean's bound on the safe side).
double statistic_of(const Target& t, const Summary& s) {
  if (t.ci95) return t.at_most ? s.ci95_high : s.ci95_low;
  switch (t.statistic) {
    case Statistic::mean:
      return s.mean;
    case Statistic::p5:
      return s.p5;
    case Statistic::p50:
      return s.p50;
    case Statistic::p95:
      return s.p95;
    case Statistic::max:
      return s.max;
    case Statistic::min:
      return s.min;
  }
  return kNaN;
}

bool meets(const Target& t, double v) {
  return std::isfinite(v) && (t.at_most ? v <= t.limit : v >= t.limit);
}

/// Runs candidates on every route of the plan, one batch at a time.
class Evaluator {
 public:
  Evaluator(const SizingPlan& plan, int threads, sim::HandlingMaps& maps)
      : plan_(plan), threads_(threads), maps_(maps) {}

  std::vector<Evaluation> run(const std::vector<double>& xs, const std::string* swept_value,
                              const std::string& stage) {
    Plan batch = plan_.routes;
    batch.points.clear();
    for (double x : xs) batch.points.push_back(candidate(plan_, x, swept_value));
    std::vector<std::size_t> jobs(batch.jobs());
    std::iota(jobs.begin(), jobs.end(), std::size_t{0});
    const std::vector<JobResult> results = run_jobs(batch, jobs, threads_, maps_);
    jobs_ += results.size();
    io::checkpoint("batch");  // SIGINT, SIGTERM: no result, the earlier one stays
    const std::size_t per_point = batch.routes_per_point(), nfig = figure_defs().size();
    std::vector<Evaluation> out;
    for (std::size_t p = 0; p < xs.size(); ++p) {
      Evaluation e;
      e.x = xs[p];
      e.stage = stage;
      e.figures.assign(nfig, {});
      for (std::size_t r = 0; r < per_point; ++r) {
        const JobResult& jr = results[p * per_point + r];
        if (!jr.failure.empty()) ++e.failed;
        for (std::size_t fi = 0; fi < nfig; ++fi) e.figures[fi].push_back(jr.figures[fi]);
      }
      e.all_met = true;
      for (const Target& t : plan_.targets) {
        const double v = statistic_of(t, summarise(e.figures[t.column]));
        e.values.push_back(v);
        e.met.push_back(meets(t, v) ? 1 : 0);
        e.all_met = e.all_met && meets(t, v);
      }
      out.push_back(std::move(e));
    }
    return out;
  }
  std::size_t jobs() const { return jobs_; }

 private:
  const SizingPlan& plan_;
  int threads_;
  sim::HandlingMaps& maps_;
  std::size_t jobs_ = 0;
};

/// Indices of `c`'s evaluations in increasing x.
std::vector<std::size_t> by_x(const SizingCase& c) {
  std::vector<std::size_t> idx(c.evaluations.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::sort(idx.begin(), idx.end(),
            [&](std::size_t a, std::size_t b) { return c.evaluations[a].x < c.evaluations[b].x; });
  return idx;
}

/// The first place where target `ti`'s values, in increasing x over `idx`, move against its
/// declared direction by more than rounding (1e-9 relative); empty when they do not.
std::string monotone_violation(const SizingPlan& plan, const SizingCase& c, std::size_t ti,
                               const std::vector<std::size_t>& idx) {
  const Target& t = plan.targets[ti];
  const Evaluation* prev = nullptr;
  for (std::size_t i : idx) {
    const Evaluation& e = c.evaluations[i];
    if (!std::isfinite(e.values[ti])) continue;
    if (prev) {
      const double a = prev->values[ti], b = e.values[ti];
      const double eps = 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
      const bool against = t.monotone == Monotone::increasing ? b < a - eps : b > a + eps;
      if (against)
        return fmt::format("{} at {} = {}, {} at {}", num(a), plan.minimised.key, num(prev->x),
                           num(b), num(e.x));
    }
    prev = &e;
  }
  return "";
}

std::vector<double> interior(double lo, double hi) {
  std::vector<double> xs;
  for (int k = 1; k <= kRefinedPoints; ++k)
    xs.push_back(lo + (hi - lo) * k / (kRefinedPoints + 1.0));
  return xs;
}

/// The search of one case (one value of the swept variable, or the only case), in the stages
/// of docs/sizing.md "Algorithm".
class CaseSearch {
 public:
  CaseSearch(const SizingPlan& plan, const std::string* swept_value, Evaluator& ev,
             const std::function<void(const std::string&)>& progress)
      : plan_(plan),
        f_(plan.minimised),
        nt_(plan.targets.size()),
        swept_value_(swept_value),
        ev_(ev),
        progress_(progress) {
    if (swept_value) c_.swept_value = *swept_value;
  }

  SizingCase run() {
    if (f_.is_catalogue()) {
      search_catalogue();
      note_best_values();
      note_failed_jobs();
      return std::move(c_);
    }
    evaluate(first_grid(f_), "grid");
    check_declared_monotone();
    search();
    check_monotone_after_search();
    note_best_values();
    note_failed_jobs();
    return std::move(c_);
  }

 private:
  /// Evaluates the candidates of `xs` not yet evaluated; "" when it did, else why it did not.
  std::string evaluate(const std::vector<double>& xs, const std::string& stage) {
    std::vector<double> todo;
    for (double x : xs) {
      bool known = std::find(todo.begin(), todo.end(), x) != todo.end();
      for (const auto& e : c_.evaluations) known = known || e.x == x;
      if (!known) todo.push_back(x);
    }
    if (todo.empty())
      return "the search stopped: no number lies between the candidates it would split";
    if (c_.evaluations.size() + todo.size() > kMaxEvaluations)
      return fmt::format(
          "the search stopped at {} candidates (the most of one case) before its bracket was "
          "narrower than the tolerance",
          kMaxEvaluations);
    for (auto& e : ev_.run(todo, swept_value_, stage)) c_.evaluations.push_back(std::move(e));
    if (progress_) {
      const std::string where =
          swept_value_ ? fmt::format("{} = {}: ", plan_.swept->key, *swept_value_) : std::string();
      progress_(fmt::format("size  {}{} {} candidates ({} in all, {} jobs)", where, stage,
                            todo.size(), c_.evaluations.size(), ev_.jobs()));
    }
    return "";
  }

  /// Declared monotone targets checked against the grid; one that is not is searched as `none`.
  void check_declared_monotone() {
    monotone_.assign(nt_, 0);
    const std::vector<std::size_t> idx = by_x(c_);
    for (std::size_t t = 0; t < nt_; ++t) {
      if (plan_.targets[t].monotone == Monotone::none) continue;
      const std::string v = monotone_violation(plan_, c_, t, idx);
      if (v.empty()) {
        monotone_[t] = 1;
      } else {
        c_.warnings.push_back(fmt::format(
            "target {} ({}) is declared {} in {} but is not on the grid ({}); searched as "
            "monotone: none",
            t + 1, plan_.targets[t].describe(), monotone_name(plan_.targets[t].monotone), f_.key,
            v));
      }
    }
  }

  /// Narrows the bracket of the smallest candidate meeting every target; false when done.
  bool narrow(const std::vector<std::size_t>& idx, std::size_t k, bool all_monotone,
              bool& exhausted) {
    const Evaluation& hi = c_.evaluations[idx[k]];
    c_.met = true;
    c_.answer = hi.x;
    c_.answer_index = idx[k];
    if (k == 0) return false;  // met at the lower bound: nothing below it to search
    const Evaluation& lo = c_.evaluations[idx[k - 1]];
    if (hi.x - lo.x <= f_.tolerance || exhausted) {
      c_.below = lo.x;
      for (std::size_t t = 0; t < nt_; ++t)
        if (!lo.met[t]) c_.binding.push_back(t);
      return false;
    }
    const std::string why = all_monotone ? evaluate({lo.x + (hi.x - lo.x) / 2}, "bisection")
                                         : evaluate(interior(lo.x, hi.x), "refined");
    if (!why.empty()) {
      exhausted = true;
      c_.warnings.push_back(why);
    }
    return true;
  }

  /// No candidate meets every target: refines between neighbours where one could (every target
  /// met at one end or the other; with monotone targets there is at most one such gap). False
  /// when there is no such gap or the search stopped.
  bool refine_unmet(const std::vector<std::size_t>& idx) {
    std::vector<double> xs;
    for (std::size_t i = 0; i + 1 < idx.size(); ++i) {
      const Evaluation& a = c_.evaluations[idx[i]];
      const Evaluation& b = c_.evaluations[idx[i + 1]];
      if (b.x - a.x <= f_.tolerance) continue;
      bool could = true;
      for (std::size_t t = 0; t < nt_; ++t) could = could && (a.met[t] || b.met[t]);
      if (could) {
        const auto in = interior(a.x, b.x);
        xs.insert(xs.end(), in.begin(), in.end());
      }
    }
    if (xs.empty()) return false;
    const std::string why = evaluate(xs, "refined");
    if (!why.empty()) {
      c_.warnings.push_back(why);
      return false;
    }
    return true;
  }

  /// A catalogue (docs/sizing.md "Catalogue sizing"): each datasheet in the search order, one
  /// batch each, until one meets every target; the one before it is `below`.
  void search_catalogue() {
    for (std::size_t k = 0; k < f_.catalogue.size(); ++k) {
      const std::string why = evaluate({static_cast<double>(k)}, "catalogue");
      if (!why.empty()) {
        c_.warnings.push_back(why);
        return;
      }
      const Evaluation& e = c_.evaluations.back();
      if (!e.all_met) continue;
      c_.met = true;
      c_.answer = e.x;
      c_.answer_index = c_.evaluations.size() - 1;
      if (k > 0) {
        const Evaluation& lo = c_.evaluations[c_.answer_index - 1];
        c_.below = lo.x;
        for (std::size_t t = 0; t < nt_; ++t)
          if (!lo.met[t]) c_.binding.push_back(t);
      }
      return;
    }
  }

  void search() {
    const bool all_monotone =
        std::all_of(monotone_.begin(), monotone_.end(), [](char m) { return m != 0; });
    bool exhausted = false;
    for (;;) {
      const std::vector<std::size_t> idx = by_x(c_);
      std::size_t k = 0;
      while (k < idx.size() && !c_.evaluations[idx[k]].all_met) ++k;
      const bool more =
          k < idx.size() ? narrow(idx, k, all_monotone, exhausted) : refine_unmet(idx);
      if (!more) break;
    }
  }

  /// A target searched as monotone that the later candidates show is not.
  void check_monotone_after_search() {
    const std::vector<std::size_t> idx = by_x(c_);
    for (std::size_t t = 0; t < nt_; ++t) {
      if (!monotone_[t]) continue;
      const std::string v = monotone_violation(plan_, c_, t, idx);
      if (!v.empty())
        c_.warnings.push_back(fmt::format(
            "target {} ({}) is declared {} in {} but is not over the candidates of the search "
            "({}); the answer assumed it was",
            t + 1, plan_.targets[t].describe(), monotone_name(plan_.targets[t].monotone), f_.key,
            v));
    }
  }

  /// Each target's best value, and where; a warning for a target without a value somewhere.
  void note_best_values() {
    const std::vector<std::size_t> idx = by_x(c_);
    for (std::size_t t = 0; t < nt_; ++t) {
      TargetBest b;
      b.value = kNaN;
      for (std::size_t i : idx) {
        const Evaluation& e = c_.evaluations[i];
        b.met_somewhere = b.met_somewhere || e.met[t];
        const double v = e.values[t];
        if (!std::isfinite(v)) continue;
        if (!std::isfinite(b.value) || (plan_.targets[t].at_most ? v < b.value : v > b.value)) {
          b.value = v;
          b.x = e.x;
        }
      }
      c_.best.push_back(b);
      std::size_t none = 0;
      for (const auto& e : c_.evaluations) none += std::isfinite(e.values[t]) ? 0 : 1;
      if (none > 0)
        c_.warnings.push_back(fmt::format(
            "target {} ({}): no value at {} of {} candidates (the figure is none on every route "
            "there); counted as not met",
            t + 1, plan_.targets[t].describe(), none, c_.evaluations.size()));
    }
  }

  void note_failed_jobs() {
    for (const auto& e : c_.evaluations)
      if (e.failed > 0)
        c_.warnings.push_back(fmt::format(
            "at {} = {}: {} of {} jobs ended in a numerical failure; their figures are left out",
            f_.key, value_text(f_, e.x), e.failed,
            e.figures.empty() ? 0 : e.figures.front().size()));
  }

  const SizingPlan& plan_;
  const FreeVariable& f_;
  const std::size_t nt_;
  const std::string* swept_value_;
  Evaluator& ev_;
  const std::function<void(const std::string&)>& progress_;
  SizingCase c_;
  std::vector<char> monotone_;  ///< per target: searched as monotone
};

}  // namespace

Sizing run_sizing(const SizingPlan& plan, int threads, sim::HandlingMaps& maps,
                  const std::function<void(const std::string&)>& progress) {
  Evaluator ev(plan, threads, maps);
  Sizing s;
  if (plan.swept)
    for (const auto& v : plan.swept->values)
      s.cases.push_back(CaseSearch(plan, &v, ev, progress).run());
  else
    s.cases.push_back(CaseSearch(plan, nullptr, ev, progress).run());
  s.met = std::all_of(s.cases.begin(), s.cases.end(), [](const SizingCase& c) { return c.met; });
  for (std::size_t i = 0; plan.swept && i < s.cases.size(); ++i)
    if (s.cases[i].met && (!s.smallest || s.cases[i].answer < s.cases[*s.smallest].answer))
      s.smallest = i;
  s.jobs = ev.jobs();
  return s;
}

}  // namespace iwdsim::campaign
