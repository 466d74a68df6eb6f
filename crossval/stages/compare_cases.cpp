#include "crossval/stages/compare_cases.hpp"

#include <algorithm>
#include <cmath>

namespace stiffx::crossval {

ComparisonResult compare_cases(const ComparisonSpec& spec, const CaseRun& a, const CaseRun& b) {
  ComparisonResult res;
  res.spec = &spec;
  res.case_a = a.c->name;
  res.case_b = b.c->name;
  const PoseRun &pa = a.first(), &pb = b.first();
  res.pose_a = pa.placement.pose_name;
  res.pose_b = pb.placement.pose_name;
  res.load_a = pa.load;
  res.load_b = pb.load;
  using R = ComparisonSpec::Relation;
  for (ModelKind m : kModelKinds) {
    const ModelResult &ma = pa.model(m), &mb = pb.model(m);
    if (!ma.available() || !mb.available()) continue;
    const Twist da = ma.C * pa.load, db = mb.C * pb.load;
    for (int i = 0; i < 6; ++i) {
      ComparisonRow row;
      row.model = m;
      row.dof = i;
      row.a = da[i];
      row.b = db[i];
      row.ratio = std::abs(da[i]) / std::abs(db[i]);
      row.expect = spec.expect[static_cast<std::size_t>(i)];
      row.judged = row.expect != R::none;
      row.agrees = row.expect == R::less      ? row.ratio < 1
                   : row.expect == R::greater ? row.ratio > 1
                   : row.expect == R::close
                       ? row.ratio > spec.close_low && row.ratio < spec.close_high
                       : true;
      for (const auto& k : spec.known)
        if (k.dof == i &&
            (k.models.empty() || std::find(k.models.begin(), k.models.end(), m) != k.models.end()))
          row.known = &k;
      res.rows.push_back(row);
    }
  }
  return res;
}

}  // namespace stiffx::crossval
