// smap topology: the canonical system of loops (dissertation 5.3; Lazarus, Pocchiola, Vegter and
// Verroust 2001): 2g loops a_1, b_1, ..., a_g, b_g through the base point whose cut reads the
// canonical word a_1 b_1 a_1^-1 b_1^-1 ... a_g b_g a_g^-1 b_g^-1.
//
// A system of loops is a polygon schema: cut_to_disk reads it as a word in the loops, each loop
// once forward and once backward. A diagonal of the 4g-gon between two of its corners (all
// copies of the base point), traced through the inside of the cut disk, is a new loop through the
// base point that meets the others only there; putting it in place of a loop whose two sides it
// separates is the classical cut-and-paste of polygon schemata (cut along the diagonal, glue the
// two pieces along that loop), and the new system reads the pasted word. The word algebra below
// is pure and is what the geometric steps follow; each geometric step is checked against it.
//
// Normalization (see canonical_loops.cpp for the argument): a run K of finished handles
// x y x^-1 y^-1 grows by one handle in at most two steps, so at most 2(g - 1) steps in all.
// cut_to_disk numbers the corners from the polygon's lowest-numbered boundary half-edge, which a
// relabelling cannot move to a handle boundary when g >= 2; one more step re-traces the b loop of
// one handle, in its own homotopy class, through a face numbered below every half-edge of the
// other loops (the candidate giving the shortest loop), which makes corner 0 a handle boundary.
// After that the loops are relabelled and oriented so that
// cut_to_disk reads side 4i as a_i forward, 4i + 1 as b_i forward, 4i + 2 as a_i backward and
// 4i + 3 as b_i backward: side_loop = {0, 1, 0, 1, 2, 3, 2, 3, ...}, side_sign = {+1, +1, -1, -1, ...},
// side_partner[4i] = 4i + 2, side_partner[4i + 1] = 4i + 3.
//
// Sign convention: with intersection_number's (a . b = +1 when b crosses a from right to left),
// a_i . b_i = +1 and every other pair of distinct loops has intersection 0, so the intersection
// matrix in the order a_1, b_1, ..., a_g, b_g is the symplectic form J = diag([[0, 1], [-1, 0]], ...).
// This is forced by the word: the polygon's interior is on the left of its boundary, a_i runs
// along the bottom and the top of the i-th square, b_i up its right and left sides.
#pragma once

#include "core/progress.h"
#include "topology/cut_to_disk.h"
#include "topology/system_of_loops.h"

#include <vector>

namespace smap::topology {

// One side of a polygon schema: loop `loop` run forward (sign +1) or backward (-1).
struct SchemaSide {
    int loop = -1;
    int sign = +1;
    bool operator==(const SchemaSide& other) const { return loop == other.loop && sign == other.sign; }
    bool operator!=(const SchemaSide& other) const { return !(*this == other); }
};
// A schema word, side s running from corner s to corner s + 1 (cyclically).
using SchemaWord = std::vector<SchemaSide>;

// The word cut_to_disk reads (side_loop, side_sign), from its corner 0.
SchemaWord schema_word(const DiskCut& cut);

// How many points the corners of the glued polygon become (1 for a system of loops); throws
// SMAP_ERROR_INVALID_ARGUMENT unless every loop 0 .. n/2 - 1 occurs once with each sign.
int schema_vertex_count(const SchemaWord& word);

// The cut-and-paste: cut the polygon along a diagonal z from corner from_corner to corner
// to_corner, glue the two pieces along replaced_loop, and call z replaced_loop (oriented from
// from_corner to to_corner). Returns the new word as a cyclic word (its rotation is not
// specified: compare with word_rotation). Throws SMAP_ERROR_INVALID_ARGUMENT if the corners are
// equal or out of range, or the diagonal does not separate the two sides of replaced_loop.
SchemaWord cut_and_paste(const SchemaWord& word, int from_corner, int to_corner, int replaced_loop);

// r such that b[s] == a[(s + r) % n] for every s, or -1 if b is not a rotation of a.
int word_rotation(const SchemaWord& a, const SchemaWord& b);

// k in 0..3 such that the handles x y x^-1 y^-1 start at sides k, k + 4, ... (the word is canonical
// up to names and orientations when read from corner k), or -1 if it is not canonical cyclically.
int canonical_block_offset(const SchemaWord& word);

// One cut-and-paste step; `word` is the word after it (in the rotation cut_and_paste returns),
// and the corners of the next step refer to it.
struct CutAndPasteStep {
    int from_corner = -1, to_corner = -1, replaced_loop = -1;
    SchemaWord word;
};

// The steps that take a system-of-loops word (one vertex) to a cyclically canonical word,
// at most 2(g - 1) of them; the first step's corners refer to `word`. Throws
// SMAP_ERROR_INVALID_ARGUMENT for a word that is not one of a system of loops.
std::vector<CutAndPasteStep> normalization_steps(const SchemaWord& word);

// One geometric cut-and-paste: loop replaced_loop of `system` becomes the shortest diagonal of
// cut_to_disk(system) from corner from_corner to corner to_corner through the inside of the disk
// (edges split where there is no room, as system_of_loops does). The result's cut reads
// cut_and_paste(schema_word(cut_to_disk(system)), from_corner, to_corner, replaced_loop) up to
// rotation (checked: SMAP_ERROR_INTERNAL otherwise). Same mesh conventions as below.
SystemOfLoops replace_loop_by_diagonal(const SystemOfLoops& system, int from_corner, int to_corner, int replaced_loop,
                                       const Progress& progress = {});

// Reorders/rebuilds a system of loops (genus g >= 1; holes allowed, the diagonals stay off them)
// into the canonical one above, same base vertex. The mesh keeps the input's vertices first, in
// order, and the input's faces in order (splits append, as RefinableMesh); face_origin is the
// face of the surface given to system_of_loops (composed with the input's face_origin);
// split_count adds the vertices the diagonals needed to the input's. Throws
// SMAP_ERROR_INVALID_ARGUMENT if `system` is not a system of loops of genus >= 1,
// SMAP_ERROR_INTERNAL (naming the step) if a bounded number of steps does not reach the canonical
// word, SMAP_ERROR_CANCELLED if the progress callback asks to stop (checked between steps).
SystemOfLoops canonical_system_of_loops(const SystemOfLoops& system, const Progress& progress = {});

}  // namespace smap::topology
