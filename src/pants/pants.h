// smap pants: consistent pants decompositions (dissertation chapter 4).
//
//   pants_decomposition.h  punches at markers, then the base patch cut into pairs of pants by
//                          shortest cycles homotopic to products of boundaries (4.3, 4.4.2)
#pragma once

#include "pants/pants_decomposition.h"
