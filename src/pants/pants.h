// smap pants: consistent pants decompositions (dissertation chapter 4).
//
//   pants_decomposition.h  punches at markers, the handle patches of a genus >= 1 surface (its
//                          boundaries closed by cones for its loops), then the base patch cut
//                          into pairs of pants by shortest cycles homotopic to products of
//                          boundaries, guiding curves steering chosen cycles (4.3, 4.4.1 to
//                          4.4.3, 4.4.6)
//   handle_patches.h       disjoint handle pairs, waists and handle cycles (4.4.1, 4.4.3), and
//                          the pulled metric of tie-breaks and guides
#pragma once

#include "pants/pants_decomposition.h"
