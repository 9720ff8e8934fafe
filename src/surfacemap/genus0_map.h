// smap surfacemap: the map between two closed genus-0 surfaces through their sphere maps.
//
// Both surfaces are mapped conformally onto the unit sphere (conformal/sphere_map.h), the
// source's sphere map is aligned to the target's (alignment.h: landmarks or the default), and the
// map is the SphericalLink between the two embeddings: a point of S1 goes to its aligned sphere
// position, which point location finds on S2's spherical triangles. Where a sphere map is
// bijective only on a refinement of its mesh (conformal/certificate.h), the spherical link joins
// the refined surfaces and refinement links (refinement_link.h) carry it back: the map's tables
// index the input meshes. Where the straight image triangles of the source's faces fold, the
// source is refined there (fold_refinement.h): the map's source() is then that refinement, the
// input's vertices first and in order. The target stays as given, so the tables index it (texture
// transfer refines its own copy where UVs would flip, apps/texture_transfer.h). Errors name the surface:
// "target: ..." for a target that is not one closed genus-0 component, for example.
#pragma once

#include "conformal/sphere_map.h"
#include "core/progress.h"
#include "surfacemap/alignment.h"
#include "surfacemap/fold_refinement.h"
#include "surfacemap/surface_map.h"

#include <memory>
#include <string>
#include <vector>

namespace smap::surfacemap {

struct Genus0Options {
    conformal::SphereMapOptions sphere;
    std::vector<Landmark> landmarks;
    // Rounds of refine_where_folded (fold_refinement.h) on the source; 0 keeps the source as
    // given even where its straight image triangles fold.
    int fold_refinement_rounds = 6;
};

struct SphereMapSummary {
    std::string method;
    int iterations = 0;
    double residual = 0.0;
    bool converged = true;
    // Vertices the sphere map's common subdivision added (conformal/certificate.h): the spherical
    // link then joins the refined surface, and a refinement link carries it to the input mesh.
    int added_vertices = 0;
};

struct Genus0Stats {
    SphereMapSummary source_sphere, target_sphere;
    double sphere_map_seconds = 0.0;
    double alignment_seconds = 0.0;
    double point_location_seconds = 0.0;  // building the locators and both vertex tables
    FoldRefinement fold_refinement;       // of the source, where its image triangles folded
    double fold_refinement_seconds = 0.0;
};

struct Genus0Map {
    SurfaceMap map;
    Alignment alignment;
    Genus0Stats stats;
};

Genus0Map map_genus0(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                     const Genus0Options& options = {}, const Progress& progress = {});

}  // namespace smap::surfacemap
