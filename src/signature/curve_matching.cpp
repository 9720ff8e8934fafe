#include "signature/curve_matching.h"

namespace smap::signature {

CurveMatching match_curves(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b,
                           const SignatureDistanceOptions& options) {
    CurveMatching m;
    m.rows = int(a.size());
    m.columns = int(b.size());
    m.cost.resize(a.size() * b.size());
    for (size_t i = 0; i < a.size(); ++i)
        for (size_t j = 0; j < b.size(); ++j) {
            const SignatureDistance d = signature_distance(a[i], b[j], options);
            m.cost[i * b.size() + j] = d.distance;
            m.converged = m.converged && d.converged;
        }
    m.assignment = solve_assignment(m.cost, m.rows, m.columns);
    return m;
}

}  // namespace smap::signature
