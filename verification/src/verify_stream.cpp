// sappo verify's replay of a log of any length: read, replayed and compared cycle by cycle.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sappo/geometry/text.hpp"
#include "sappo/verification/verify.hpp"

namespace sappo::verification {

geometry::Result<StreamedVerification> verify_stream(const geometry::PlanFile& plan, const coverage::Scene& scene,
                                                     const VerifyInputs& inputs, const VerifyOptions& options,
                                                     FixSink& sink) {
  using Out = geometry::Result<StreamedVerification>;
  auto log = LogReader::open(inputs.log, plan);
  if (!log.ok()) return Out::failure(*log.error);
  std::optional<TruthCursor> truth;
  if (!inputs.truth.empty()) {
    auto reader = PathReader::open(inputs.truth, PathReader::Kind::truth);
    if (!reader.ok()) return Out::failure(*reader.error);
    truth.emplace(std::move(*reader.value));
  }
  StreamedVerification s;
  // Where the plan localizes matters only against the truth: without it, no coverage grid.
  if (truth) {
    s.exact = coverage::exact_coverage(scene, plan.beacons);
    s.grid = coverage::coverage_grid(scene, plan.beacons, s.exact->beacon_regions, kTruthGridCell_m);
  }
  auto replayer = Replayer::make(plan, options);
  if (!replayer.ok()) return Out::failure(*replayer.error);
  Replayer& robots = **replayer.value;
  const coverage::CoverageGrid no_grid;
  Evaluator evaluator(plan, scene, s.grid ? *s.grid : no_grid, truth.has_value());
  CycleReader cycles(**log.value);
  std::vector<LogRow> rows;
  FixRecord fix;
  std::string first_robot;
  constexpr double kSlack_s = 1e-6;  // the files' times are written to the microsecond
  while (cycles.next(&rows)) {
    const LogRow& row = rows.front();
    if (s.readings == 0) s.log_first_t_s = row.t_s;
    s.log_last_t_s = row.t_s;
    s.readings += rows.size();
    PathPoint at;
    if (truth) {
      // One truth is one robot's path: a log of several robots cannot be compared with it.
      if (first_robot.empty()) first_robot = row.robot;
      if (row.robot != first_robot) {
        return Out::failure({inputs.log,
                             "the log holds robots " + first_robot + " and " + row.robot + " (at least), and --truth " +
                                 inputs.truth + " is one robot's path",
                             "verify each robot's rows in a log of its own with its truth"});
      }
      if (!truth->at(row.t_s, &at)) return Out::failure(*truth->error());
      const auto last = truth->last_t();
      if (row.t_s < *truth->first_t() - kSlack_s || (last && row.t_s > *last + kSlack_s))
        s.outside_truth += rows.size();
    }
    robots.cycle(rows.data(), rows.size(), &fix);
    sink.fix(fix, evaluator.add(fix, truth ? &at : nullptr));
  }
  if ((*log.value)->error()) return Out::failure(*(*log.value)->error());
  // Every row of the truth is checked, and its end known, also past the log's last time.
  if (truth && !truth->finish()) return Out::failure(*truth->error());
  if (truth && s.readings > 0) {
    s.truth_first_t_s = *truth->first_t();
    s.truth_last_t_s = *truth->last_t();
  }
  s.verification = evaluator.finish();
  s.verification.zones = robots.zones();
  s.verification.zone_switches = robots.zone_switches();
  s.verification.unheard_readings = robots.unheard();
  return Out::success(std::move(s));
}

std::string truth_span_warning(const StreamedVerification& s, const VerifyInputs& inputs) {
  if (s.outside_truth == 0) return "";
  const double first = s.truth_first_t_s, last = s.truth_last_t_s;
  return inputs.truth + " covers " + geometry::general(last - first, 4) + " s (" + geometry::general(first, 8) +
         " to " + geometry::general(last, 8) + " s) of " + inputs.log + "'s " +
         geometry::general(s.log_last_t_s - s.log_first_t_s, 4) + " s; " + std::to_string(s.outside_truth) +
         " of its " + std::to_string(s.readings) +
         " readings lie outside it and are compared with the truth's first or last point";
}

}  // namespace sappo::verification
