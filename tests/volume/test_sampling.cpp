// Farthest-point subsets with weights: where the weight is w the points come w times closer.
#include <doctest.h>

#include "volume/sampling.h"

#include <algorithm>
#include <vector>

using namespace smap;
using namespace smap::volume;

TEST_SUITE("volume") {

TEST_CASE("weighted farthest-point subsets are denser where the weight is larger") {
    // 2001 candidates evenly on [0, 2]; weight 3 on [1, 2]. Greedy farthest-point sampling
    // stops with every candidate within weighted distance r of a chosen point and the chosen
    // points at least r apart: spacings in [r, 2r] on the light half and in [r / 3, 2 r / 3] on
    // the heavy one, so the heavy half holds between 3 / 2 and 6 times as many points.
    std::vector<Vec3> line;
    std::vector<double> weights;
    for (int i = 0; i <= 2000; ++i) {
        line.emplace_back(i * 0.001, 0.0, 0.0);
        weights.push_back(i > 1000 ? 3.0 : 1.0);
    }
    const std::vector<int> chosen = farthest_point_subset(line, 200, {}, weights);
    REQUIRE(chosen.size() == 200);
    const auto heavy = std::count_if(chosen.begin(), chosen.end(), [&](int i) { return line[size_t(i)].x() > 1.0; });
    const double ratio = double(heavy) / double(200 - heavy);
    CHECK(ratio >= 1.5);
    CHECK(ratio <= 6.0);
    // Without weights the same bounds give the halves within a factor 2 of each other.
    const std::vector<int> plain = farthest_point_subset(line, 200);
    const auto right = std::count_if(plain.begin(), plain.end(), [&](int i) { return line[size_t(i)].x() > 1.0; });
    const double plain_ratio = double(right) / double(200 - right);
    CHECK(plain_ratio >= 0.5);
    CHECK(plain_ratio <= 2.0);
    CHECK(ratio > 1.4 * plain_ratio);
}

}  // TEST_SUITE
