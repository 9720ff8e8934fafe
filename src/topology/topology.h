// smap topology: the combinatorial engine under chapters 4 and 5 (shortest paths, homology,
// systems of loops, cutting to a disk, shortest homotopic cycles, handle and tunnel loops).
//
//   shortest_paths.h       Dijkstra: custom metric, several sources and targets, blocked vertices
//   guiding_metric.h       metrics that attract paths to sketches or push them off curves (4.4.6)
//   refinement.h           batched edge splits keeping vertex and face order; dangerous-edge
//                          splitting (4.4.8)
//   slice.h                slice along a path or cycle, keeping both sides and the map back
//   tree_cotree.h          tree-cotree homology basis (2g + b - 1 cycles)
//   intersection_number.h  algebraic intersection numbers of closed edge paths (and as cocycles)
//   integer_lattice.h      exact integer kernels, bases and inverses of homology lattices
//   homologous_cycles.h    shortest closed walk in an integer homology class (homology cover)
//   system_of_loops.h      greedy optimal system of loops meeting only at the base point (5.3.1)
//   cut_to_disk.h          cut along a system of loops into one 4g-gon with its side pairing
//   canonical_loops.h      canonical system of loops (word a1 b1 a1^-1 b1^-1 ...) by cut-and-paste
//   homotopic_cycles.h     shortest cycle homotopic to a boundary or a product of two (4.4.1-4.4.2)
//   handle_tunnel_loops.h  handle and tunnel loops by linking numbers, ordered as in 4.4.7
#pragma once

#include "topology/canonical_loops.h"
#include "topology/cut_to_disk.h"
#include "topology/guiding_metric.h"
#include "topology/handle_tunnel_loops.h"
#include "topology/homologous_cycles.h"
#include "topology/homotopic_cycles.h"
#include "topology/integer_lattice.h"
#include "topology/intersection_number.h"
#include "topology/refinement.h"
#include "topology/shortest_paths.h"
#include "topology/slice.h"
#include "topology/system_of_loops.h"
#include "topology/tree_cotree.h"
