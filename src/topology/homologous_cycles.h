// smap topology: shortest closed edge walks in a given integer homology class.
//
// A class of H1(S; Z) is named by its intersection numbers with a basis of loops b_1..b_2g
// (the basis's intersection form is unimodular, so these numbers determine the class). Each
// b_j gives an intersection cocycle (intersection_number.h): summed over a walk's edges it is
// b_j . walk. A closed walk is in the class with numbers k iff the cocycle sums are k, so the
// shortest such walk is a shortest path in the homology cover of S (vertex v, cocycle sums so
// far) from (s, 0) to (s, k), minimised over the start s. The search meets in the middle: a walk
// of length L splits at one of its edges into two half-walks from s, each at most L / 2 long,
// whose sums differ by k across that edge, so Dijkstra from (s, 0) needs only the part of the
// cover within half the best length found (states are created lazily and hashed). In a cover
// that branches with every handle that is far less than the part within the whole length.
//
// Any walk with a . walk != 0 passes through a vertex of a (intersections happen at shared
// vertices), so taking every vertex of such a loop a as a start gives the shortest walk of the
// class among all closed walks: a global optimum, not a local one. A shortest walk may still
// visit a vertex twice (two passes that touch without crossing); the result says so, and keeps
// the shortest walk that does not when one of the starts gives one.
#pragma once

#include "mesh/connectivity.h"

#include <limits>
#include <vector>

namespace smap::topology {

// The 2g intersection cocycles of a basis, stored sparsely: the rows of the edges that touch
// a basis loop.
struct IntersectionCocycles {
    int dimension = 0;
    std::vector<int> edge_row;  // per edge of the connectivity: index into `rows`, -1 where every value is 0
    std::vector<std::vector<int>> rows;

    IntersectionCocycles() = default;
    IntersectionCocycles(const Connectivity& connectivity, const std::vector<std::vector<int>>& basis);
    // (b_j . walk)_j of a closed vertex path.
    std::vector<int> numbers(const Connectivity& connectivity, const std::vector<int>& walk) const;
};

struct HomologousCycle {
    std::vector<int> cycle;   // closed vertex path, front() == back(); empty if none was found
    double length = 0.0;
    bool simple = false;      // no vertex visited twice
    bool shortest = false;    // no walk of the class through the starts and allowed vertices is shorter (budget not exhausted)
    long explored_states = 0;
};

// Where and how far shortest_homologous_cycle searches.
struct CycleSearch {
    long state_budget = 0;        // cover states over all starts; when it runs out, shortest = false
    std::vector<char> allowed;    // per vertex, nonzero where walks may go; empty: everywhere
    // Only walks shorter than this are searched (the length of a walk of the class the caller
    // has): then no result with shortest = true says that no simple walk through the starts is
    // shorter than the bound.
    double upper_bound = std::numeric_limits<double>::infinity();
};

// Shortest closed walk with intersection numbers `target` with the cocycles' basis, starting
// and ending at one of `starts` (pass the vertices of a loop that the class meets
// algebraically for the global optimum), through the allowed vertices only (a band around a
// known loop of the class makes the search local and cheap). When the state budget runs out
// the result is the best walk so far (possibly none) with shortest = false.
HomologousCycle shortest_homologous_cycle(const Connectivity& connectivity, const std::vector<double>& edge_lengths,
                                          const IntersectionCocycles& cocycles, const std::vector<int>& target,
                                          const std::vector<int>& starts, const CycleSearch& search);

}  // namespace smap::topology
