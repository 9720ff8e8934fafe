// smap pants: consistent pants decompositions (dissertation chapter 4).
//
//   pants_decomposition.h  punches at markers, the handle patches of a closed genus >= 1
//                          surface, then the base patch cut into pairs of pants by shortest
//                          cycles homotopic to products of boundaries (4.3, 4.4.1 to 4.4.3)
//   handle_patches.h       disjoint handle pairs, waists and handle cycles (4.4.1, 4.4.3)
#pragma once

#include "pants/pants_decomposition.h"
