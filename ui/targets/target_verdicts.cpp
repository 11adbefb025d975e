#include "ui/targets/target_verdicts.hpp"

#include <QCoreApplication>

namespace vizir::ui {
namespace {

QString tr(const char* s) { return QCoreApplication::translate("targets", s); }

/// The better of two verdicts for a target (ok first).
int rank(TargetVerdict v) {
  switch (v) {
    case TargetVerdict::Ok: return 0;
    case TargetVerdict::Smear: return 1;
    case TargetVerdict::TooCurved: return 2;
    case TargetVerdict::NotPlanned: return 3;
    case TargetVerdict::NotComputed: return 4;
  }
  return 4;
}

}  // namespace

TargetVerdict verdictOf(OpportunityVerdict v) {
  switch (v) {
    case OpportunityVerdict::Ok: return TargetVerdict::Ok;
    case OpportunityVerdict::SmearOver: return TargetVerdict::Smear;
    case OpportunityVerdict::TooCurved: return TargetVerdict::TooCurved;
    case OpportunityVerdict::NoAnswer: return TargetVerdict::NotPlanned;
  }
  return TargetVerdict::NotPlanned;
}

std::vector<TargetStatus> targetStatuses(const TargetsRun* run, size_t n_targets) {
  if (!run) return std::vector<TargetStatus>(n_targets);
  std::vector<TargetStatus> out(run->targets().size());
  for (TargetStatus& s : out) {
    s.verdict = TargetVerdict::NotPlanned;
    s.text = s.detail = tr("no window");
  }
  for (const Opportunity& o : run->opportunities) {
    TargetStatus& s = out.at(o.target);
    ++s.windows;
    const TargetVerdict v = verdictOf(o.quality.verdict);
    if (s.windows == 1 || rank(v) < rank(s.verdict)) {
      s.verdict = v;
      s.text = s.detail = QString::fromLatin1(toString(o.quality.verdict));
    }
  }
  if (!run->plan) return out;
  const TargetPlan& plan = *run->plan;
  const size_t n_base = plan.mission.routes.size() - plan.route_targets.size();
  for (size_t j = 0; j < plan.route_targets.size(); ++j) {
    TargetStatus& s = out.at(plan.route_targets[j]);
    s.verdict = TargetVerdict::Ok;
    s.text = tr("planned, %1 s").arg(plan.mission.routes[n_base + j].start_s, 0, 'f', 0);
    s.detail = tr("planned: route %1 from %2 s").arg(n_base + j).arg(plan.mission.routes[n_base + j].start_s, 0, 'f', 1);
  }
  for (const UnplannedTarget& u : plan.unplanned) {
    TargetStatus& s = out.at(u.target);
    s.verdict = TargetVerdict::NotPlanned;
    s.text = tr("not planned");
    s.detail = tr("not planned: %1").arg(QString::fromStdString(u.reason));
  }
  return out;
}

QColor verdictColour(TargetVerdict v) {
  switch (v) {
    case TargetVerdict::Ok: return {40, 210, 70};
    case TargetVerdict::Smear: return {245, 165, 20};
    case TargetVerdict::TooCurved: return {220, 40, 220};
    case TargetVerdict::NotPlanned: return {150, 150, 150};
    case TargetVerdict::NotComputed: return {255, 255, 255};
  }
  return {255, 255, 255};
}

QString verdictName(TargetVerdict v) {
  switch (v) {
    case TargetVerdict::Ok: return tr("ok");
    case TargetVerdict::Smear: return tr("smear");
    case TargetVerdict::TooCurved: return tr("too curved");
    case TargetVerdict::NotPlanned: return tr("not planned");
    case TargetVerdict::NotComputed: return tr("not computed");
  }
  return {};
}

}  // namespace vizir::ui
