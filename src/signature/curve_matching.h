// smap signature: matching two sets of curves by their signatures (dissertation section 3.3.1).
//
// Input: the signatures of A's curves and of B's (curve_signature.h, one sample count). Output:
// the cost matrix, cost[i * |B| + j] = signature distance from A's curve i to B's curve j
// (signature_distance.h, with the given options), and the one-to-one assignment of least total
// cost (assignment.h): for each curve of A its curve of B, -1 when B has fewer curves and it is
// left out.
#pragma once

#include "signature/assignment.h"
#include "signature/signature_distance.h"

#include <vector>

namespace smap::signature {

struct CurveMatching {
    int rows = 0, columns = 0;
    std::vector<double> cost;  // row-major, rows = A's curves
    Assignment assignment;
    bool converged = true;  // every distance's fit met its tolerance
};

CurveMatching match_curves(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b,
                           const SignatureDistanceOptions& options = {});

}  // namespace smap::signature
