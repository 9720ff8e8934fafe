// smap core: union-find over 0..n-1 with path halving, the one of the library: spanning trees
// of tree-cotree decompositions and systems of loops, connected components of meshes, fans of
// vertices in repair.
#pragma once

#include <numeric>
#include <vector>

namespace smap {

struct DisjointSets {
    std::vector<int> parent;
    explicit DisjointSets(int n) : parent(size_t(n)) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int a) {
        while (parent[size_t(a)] != a) a = parent[size_t(a)] = parent[size_t(parent[size_t(a)])];
        return a;
    }
    // False when a and b were already in one set.
    bool unite(int a, int b) {
        a = find(a);
        b = find(b);
        if (a == b) return false;
        parent[size_t(a)] = b;
        return true;
    }
};

}  // namespace smap
