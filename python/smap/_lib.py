"""Loading libsmap.so and declaring the C ABI (include/smap.h) to ctypes.

The structs below are laid out as smap.h declares them for smap 0.2; load() checks each
options struct against the size the library's *_options_default writes into struct_size, so
a header and a package that drift apart fail at import instead of corrupting memory.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
from ctypes import (POINTER, Structure, c_char_p, c_double, c_float, c_int32, c_int64, c_size_t,
                    c_uint8, c_uint32, c_uint64, c_void_p)
from pathlib import Path

#: The smap release whose header this package declares; the library must be 0.3 or a later 0.x.
PACKAGE_VERSION = (0, 4, 0)
LIBRARY_ENV = "SMAP_LIBRARY"
_SONAMES = ("libsmap.so.0", "libsmap.so")

c_double_p = POINTER(c_double)
c_float_p = POINTER(c_float)
c_int32_p = POINTER(c_int32)
c_size_t_p = POINTER(c_size_t)
c_uint8_p = POINTER(c_uint8)
handle_p = POINTER(c_void_p)

PROGRESS = ctypes.CFUNCTYPE(c_int32, c_void_p, c_double)


class MeshOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("repair", c_uint32), ("weld_tolerance", c_double),
                ("area_epsilon", c_double)]


class LoadInfo(Structure):
    _fields_ = [("warning_count", c_size_t), ("file_vertex_count", c_size_t),
                ("welded_vertex_count", c_size_t), ("kept_apart_position_count", c_size_t),
                ("kept_apart_vertex_count", c_size_t)]


class TopologyInfo(Structure):
    _fields_ = [("vertex_count", c_size_t), ("edge_count", c_size_t), ("triangle_count", c_size_t),
                ("component_count", c_size_t), ("boundary_loop_count", c_size_t),
                ("euler_characteristic", c_int64), ("genus", c_int64), ("orientable", c_int32)]


class Distortion(Structure):
    _fields_ = [("mean_dilatation", c_double), ("max_dilatation", c_double),
                ("mean_angle_error", c_double), ("max_angle_error", c_double),
                ("mean_area_distortion", c_double), ("max_area_distortion", c_double),
                ("harmonic_energy", c_double), ("flipped_count", c_size_t),
                ("degenerate_count", c_size_t), ("boundary_injective", c_int32), ("bijective", c_int32)]


class ConformalReport(Structure):
    _fields_ = [("distortion", Distortion), ("method", c_int32), ("iterations", c_int32),
                ("residual", c_double), ("converged", c_int32), ("marker", c_int32),
                ("modulus", c_double), ("cotangent_flips", c_int32)]


class DiskMapOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("method", c_int32), ("marker", c_int32),
                ("direction_vertex", c_int32), ("tangent", c_double * 3), ("tolerance", c_double),
                ("max_iterations", c_int32)]


class SphereMapOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("method", c_int32), ("tolerance", c_double),
                ("max_iterations", c_int32), ("time_step", c_double), ("puncture_face", c_int32),
                ("markers", c_int32 * 3), ("targets", c_double * 9)]


class AnnulusMapOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("inner_vertex", c_int32), ("marker", c_int32)]


class HarmonicMapOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("weights", c_int32), ("corners", c_int32_p),
                ("corner_positions", c_double_p), ("corner_count", c_size_t), ("start_vertex", c_int32)]


class UniformizationOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("solver", c_int32), ("tolerance", c_double),
                ("max_iterations", c_int32), ("gradient_step", c_double), ("base_vertex", c_int32),
                ("accept_unconverged", c_int32), ("flips", c_int32), ("max_refinements", c_int32)]


class UniformizationInfo(Structure):
    _fields_ = [("genus", c_int32), ("boundary_loops", c_int32), ("geometry", c_int32),
                ("iterations", c_int32), ("converged", c_int32), ("residual", c_double),
                ("degenerate_faces", c_int32), ("flips", c_int32), ("inexact_edges", c_int32),
                ("refined_edges", c_int32), ("total_area", c_double), ("seconds", c_double),
                ("vertex_count", c_size_t), ("face_count", c_size_t), ("side_count", c_size_t),
                ("max_gluing_error", c_double), ("relation_error", c_double),
                ("edge_length_error", c_double)]


class MapOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("sphere_method", c_int32), ("sphere_tolerance", c_double),
                ("sphere_max_iterations", c_int32), ("landmarks", c_int32_p), ("landmark_count", c_size_t),
                ("method", c_int32), ("relaxation_tolerance", c_double),
                ("relaxation_max_iterations", c_int32), ("initial_map", c_int32), ("handle_shift", c_int32),
                ("pairing", c_int32_p), ("pairing_count", c_size_t),
                ("source_curves", c_int32_p), ("source_curve_lengths", POINTER(c_size_t)),
                ("source_curve_count", c_size_t), ("target_curves", c_int32_p),
                ("target_curve_lengths", POINTER(c_size_t)), ("target_curve_count", c_size_t),
                ("curve_pairing", c_int32_p), ("source_curve_edge_ends", c_int32_p),
                ("source_curve_edge_t", POINTER(c_double)), ("target_curve_edge_ends", c_int32_p),
                ("target_curve_edge_t", POINTER(c_double)), ("surgery", c_int32_p), ("surgery_count", c_size_t),
                ("pants_relaxation_iterations", c_int32), ("source_decomposition", c_void_p),
                ("target_decomposition", c_void_p)]


class RefinedImageInfo(Structure):
    _fields_ = [("added_vertices", c_int32), ("rounds", c_int32), ("initial_deviation", c_double),
                ("final_deviation", c_double), ("reached", c_int32)]


class MapQualityInfo(Structure):
    _fields_ = [("mean_dilatation", c_double), ("max_dilatation", c_double), ("area_ratio", c_double),
                ("mean_area_distortion", c_double), ("max_area_distortion", c_double),
                ("harmonic_energy", c_double), ("conformal_energy_ratio", c_double),
                ("round_trip_error", c_double), ("flipped_triangles", c_int32),
                ("degenerate_triangles", c_int32), ("point_location_misses", c_int32),
                ("domain_flipped_triangles", c_int32), ("bijective", c_int32)]


class VolmapOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("placement", c_int32), ("offset_ratio", c_double),
                ("sphere_radius_ratio", c_double), ("source_ratio", c_double),
                ("collocation_ratio", c_double), ("source_count", c_int32), ("collocation_count", c_int32),
                ("method", c_int32), ("rank_tolerance", c_double), ("allow_rank_deficient", c_int32),
                ("threads", c_int32), ("seed", c_uint64)]


class VolmapInfo(Structure):
    _fields_ = [("boundary_vertex_count", c_size_t), ("source_count", c_size_t),
                ("collocation_count", c_size_t), ("rank", c_size_t), ("dimension", c_size_t),
                ("method", c_int32), ("condition_is_estimate", c_int32), ("condition_number", c_double),
                ("rank_tolerance", c_double), ("model_size", c_double), ("offset_distance", c_double),
                ("sphere_radius", c_double), ("min_source_distance", c_double),
                ("placement_seconds", c_double), ("factorization_seconds", c_double)]


class VolmapFit(Structure):
    _fields_ = [("effective_rank", c_double), ("regularization", c_double),
                ("collocation_error", c_double), ("held_out_error", c_double),
                ("held_out_tolerance", c_double)]


class VolmapMeasureOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("grid_resolution", c_int32), ("lambda_", c_double),
                ("mu", c_double)]


class VolmapMeasures(Structure):
    _fields_ = [("c_error", c_double), ("c_error_rms", c_double), ("c_error_max", c_double),
                ("held_out_rms", c_double), ("held_out_max", c_double), ("harmonic_energy", c_double),
                ("normalized_harmonic_energy", c_double), ("deformation_energy", c_double),
                ("max_strain", c_double), ("min_jacobian_determinant", c_double),
                ("fold_fraction", c_double), ("grid_volume", c_double), ("source_volume", c_double),
                ("target_volume", c_double), ("grid_sample_count", c_size_t), ("folded_count", c_size_t)]


# Options structs and the call that fills each with its defaults.

class SignatureOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("samples", c_int32), ("marker", c_int32),
                ("direction_vertex", c_int32), ("boundary_marker", c_int32)]


class SignatureInfo(Structure):
    _fields_ = [("sample_count", c_size_t), ("closed_surface", c_int32), ("plus_side_left", c_int32),
                ("marker", c_int32), ("minus_marker", c_int32), ("boundary_marker", c_int32),
                ("modulus", c_double), ("plus_vertices", c_size_t), ("minus_vertices", c_size_t)]


class SignatureDistanceOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("starts", c_int32), ("max_iterations", c_int32),
                ("tolerance", c_double), ("fit_rotation", c_int32), ("symmetric", c_int32),
                ("metric", c_int32)]


class SignatureFit(Structure):
    _fields_ = [("distance", c_double), ("centre", c_double * 2), ("rotation", c_double),
                ("domain_shift", c_double), ("iterations", c_int32), ("converged", c_int32)]


class ShapeDistanceOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("beta", c_double), ("latitudes", c_int32),
                ("spread_rotations", c_int32), ("refined", c_int32), ("sphere_method", c_int32),
                ("log_conformal_factor", c_int32)]


class ShapeDistanceReport(Structure):
    _fields_ = [("distance", c_double), ("energy", c_double), ("lambda_energy", c_double),
                ("curvature_energy", c_double), ("rotation", c_double * 9), ("converged", c_int32)]

class DecompositionOptions(Structure):
    _fields_ = [("struct_size", c_size_t), ("markers", c_int32_p), ("marker_count", c_size_t),
                ("order", c_int32_p), ("order_count", c_size_t),
                ("handle_order", c_int32_p), ("handle_order_count", c_size_t),
                ("guide_cycles", c_int32_p), ("guide_point_counts", POINTER(c_size_t)),
                ("guide_points", POINTER(c_double)), ("guide_strengths", POINTER(c_double)),
                ("guide_radii", POINTER(c_double)), ("guide_count", c_size_t)]


class CycleInfo(Structure):
    _fields_ = [("kind", c_int32), ("origin", c_int32), ("left", c_int32), ("right", c_int32),
                ("length", c_double), ("vertex_count", c_size_t)]

OPTIONS_DEFAULTS = {
    MeshOptions: "smap_mesh_options_default",
    DiskMapOptions: "smap_disk_map_options_default",
    SphereMapOptions: "smap_sphere_map_options_default",
    AnnulusMapOptions: "smap_annulus_map_options_default",
    HarmonicMapOptions: "smap_harmonic_map_options_default",
    UniformizationOptions: "smap_uniformization_options_default",
    MapOptions: "smap_map_options_default",
    VolmapOptions: "smap_volmap_options_default",
    VolmapMeasureOptions: "smap_volmap_measure_options_default",
    SignatureOptions: "smap_signature_options_default",
    SignatureDistanceOptions: "smap_signature_distance_options_default",
    ShapeDistanceOptions: "smap_shape_distance_options_default",
    DecompositionOptions: "smap_decomposition_options_default",
}

S = c_int32  # smap_status (an int-sized enum)
H = c_void_p  # any opaque handle
# name: (result type, argument types), in the header's order.
SIGNATURES: dict[str, tuple[object, list[object]]] = {
    "smap_version": (c_int32, []),
    "smap_status_string": (c_char_p, [c_int32]),
    "smap_last_error": (c_char_p, []),
    # meshes
    "smap_mesh_options_default": (S, [POINTER(MeshOptions)]),
    "smap_mesh_options_default_sized": (S, [POINTER(MeshOptions), c_size_t]),
    "smap_mesh_create": (S, [c_double_p, c_size_t, c_int32_p, c_size_t, POINTER(MeshOptions), handle_p]),
    "smap_mesh_clone": (S, [H, handle_p]),
    "smap_mesh_destroy": (None, [H]),
    "smap_mesh_load": (S, [c_char_p, POINTER(MeshOptions), handle_p]),
    "smap_mesh_load_memory": (S, [c_void_p, c_size_t, c_char_p, POINTER(MeshOptions), handle_p]),
    "smap_mesh_save": (S, [H, c_char_p]),
    "smap_mesh_save_memory": (S, [H, c_char_p, c_void_p, c_size_t, c_size_t_p]),
    "smap_mesh_repair_report": (S, [H, POINTER(c_char_p)]),
    "smap_mesh_load_info": (S, [H, POINTER(LoadInfo)]),
    "smap_mesh_load_warning": (S, [H, c_size_t, POINTER(c_char_p)]),
    "smap_mesh_load_report": (S, [H, POINTER(c_char_p)]),
    "smap_mesh_vertex_count": (S, [H, c_size_t_p]),
    "smap_mesh_triangle_count": (S, [H, c_size_t_p]),
    "smap_mesh_edge_count": (S, [H, c_size_t_p]),
    "smap_mesh_copy_positions": (S, [H, c_double_p, c_size_t]),
    "smap_mesh_copy_triangles": (S, [H, c_int32_p, c_size_t]),
    "smap_mesh_set_positions": (S, [H, c_double_p, c_size_t]),
    "smap_mesh_topology": (S, [H, POINTER(TopologyInfo)]),
    "smap_mesh_has_uvs": (S, [H, c_int32_p]),
    "smap_mesh_copy_uvs": (S, [H, c_float_p, c_size_t]),
    "smap_mesh_set_uvs": (S, [H, c_float_p, c_size_t]),
    "smap_mesh_texture_size": (S, [H, c_size_t_p]),
    "smap_mesh_copy_texture": (S, [H, c_uint8_p, c_size_t]),
    "smap_mesh_set_texture": (S, [H, c_uint8_p, c_size_t]),
    "smap_mesh_texture_wrap": (S, [H, c_int32_p, c_int32_p]),
    "smap_mesh_primitive": (S, [c_int32, c_int32, c_double, c_double, c_double, handle_p]),
    # conformal maps
    "smap_disk_map_options_default": (S, [POINTER(DiskMapOptions)]),
    "smap_disk_map_options_default_sized": (S, [POINTER(DiskMapOptions), c_size_t]),
    "smap_sphere_map_options_default": (S, [POINTER(SphereMapOptions)]),
    "smap_sphere_map_options_default_sized": (S, [POINTER(SphereMapOptions), c_size_t]),
    "smap_annulus_map_options_default": (S, [POINTER(AnnulusMapOptions)]),
    "smap_annulus_map_options_default_sized": (S, [POINTER(AnnulusMapOptions), c_size_t]),
    "smap_harmonic_map_options_default": (S, [POINTER(HarmonicMapOptions)]),
    "smap_harmonic_map_options_default_sized": (S, [POINTER(HarmonicMapOptions), c_size_t]),
    "smap_disk_map": (S, [H, POINTER(DiskMapOptions), PROGRESS, c_void_p, c_double_p, c_size_t,
                          POINTER(ConformalReport)]),
    "smap_sphere_map": (S, [H, POINTER(SphereMapOptions), PROGRESS, c_void_p, c_double_p, c_size_t,
                            POINTER(ConformalReport)]),
    "smap_annulus_map": (S, [H, POINTER(AnnulusMapOptions), PROGRESS, c_void_p, c_double_p, c_size_t,
                             POINTER(ConformalReport)]),
    "smap_disk_map_refined": (S, [H, POINTER(DiskMapOptions), PROGRESS, c_void_p, handle_p, handle_p,
                                  POINTER(ConformalReport)]),
    "smap_sphere_map_refined": (S, [H, POINTER(SphereMapOptions), PROGRESS, c_void_p, handle_p, handle_p,
                                    POINTER(ConformalReport)]),
    "smap_annulus_map_refined": (S, [H, POINTER(AnnulusMapOptions), PROGRESS, c_void_p, handle_p, handle_p,
                                     POINTER(ConformalReport)]),
    "smap_harmonic_map": (S, [H, POINTER(HarmonicMapOptions), PROGRESS, c_void_p, c_double_p, c_size_t,
                              POINTER(ConformalReport)]),
    "smap_mesh_image_distortion": (S, [H, c_double_p, c_int32, c_size_t, POINTER(Distortion)]),
    # topology
    "smap_loops_compute": (S, [H, c_int32, c_int32, PROGRESS, c_void_p, handle_p]),
    "smap_loops_destroy": (None, [H]),
    "smap_loops_count": (S, [H, c_size_t_p]),
    "smap_loops_genus": (S, [H, c_int32_p]),
    "smap_loops_base_vertex": (S, [H, c_int32_p]),
    "smap_loops_vertex_count": (S, [H, c_size_t, c_size_t_p]),
    "smap_loops_copy_loop": (S, [H, c_size_t, c_int32_p, c_size_t]),
    "smap_loops_length": (S, [H, c_size_t, c_double_p]),
    "smap_loops_role": (S, [H, c_size_t, c_int32_p]),
    "smap_loops_mesh": (S, [H, handle_p]),
    "smap_loops_intersection": (S, [H, c_size_t, c_size_t, c_int32_p]),
    "smap_intersection_number": (S, [H, c_int32_p, c_size_t, c_int32_p, c_size_t, c_int32_p]),
    "smap_shortest_path": (S, [H, c_int32, c_int32, c_int32_p, c_size_t, c_size_t_p]),
    "smap_loops_cut_to_disk": (S, [H, PROGRESS, c_void_p, handle_p]),
    "smap_loops_cut_count": (S, [H, c_int32, c_size_t_p]),
    "smap_loops_copy_cut": (S, [H, c_int32, c_int32_p, c_size_t]),
    # uniformization
    "smap_uniformization_options_default": (S, [POINTER(UniformizationOptions)]),
    "smap_uniformization_options_default_sized": (S, [POINTER(UniformizationOptions), c_size_t]),
    "smap_uniformization_metric": (S, [H, POINTER(UniformizationOptions), PROGRESS, c_void_p, c_double_p,
                                       c_size_t, c_double_p, c_size_t, POINTER(UniformizationInfo)]),
    "smap_uniformize": (S, [H, POINTER(UniformizationOptions), PROGRESS, c_void_p, handle_p]),
    "smap_layout_destroy": (None, [H]),
    "smap_layout_info": (S, [H, POINTER(UniformizationInfo)]),
    "smap_layout_copy_surface": (S, [H, c_double_p, c_size_t, c_int32_p, c_size_t]),
    "smap_layout_copy_metric": (S, [H, c_double_p, c_size_t, c_double_p, c_size_t]),
    "smap_layout_copy_corner_positions": (S, [H, c_double_p, c_size_t]),
    "smap_layout_copy_sides": (S, [H, c_double_p, c_size_t, c_int32_p, c_size_t, c_double_p, c_size_t]),
    "smap_layout_copy_edge_sides": (S, [H, c_int32_p, c_size_t]),
    "smap_layout_locate": (S, [H, c_int32, c_double_p, c_double_p]),
    # surface maps
    "smap_map_options_default": (S, [POINTER(MapOptions)]),
    "smap_map_options_default_sized": (S, [POINTER(MapOptions), c_size_t]),
    "smap_map_create": (S, [H, H, POINTER(MapOptions), PROGRESS, c_void_p, handle_p]),
    "smap_map_destroy": (None, [H]),
    "smap_map_invert": (S, [H, handle_p]),
    "smap_map_compose": (S, [H, H, handle_p]),
    "smap_map_source": (S, [H, handle_p]),
    "smap_map_target": (S, [H, handle_p]),
    "smap_map_source_vertex_count": (S, [H, c_size_t_p]),
    "smap_map_target_vertex_count": (S, [H, c_size_t_p]),
    "smap_map_source_triangle_count": (S, [H, c_size_t_p]),
    "smap_map_target_triangle_count": (S, [H, c_size_t_p]),
    "smap_map_copy_forward": (S, [H, c_int32_p, c_size_t, c_double_p, c_size_t]),
    "smap_map_copy_inverse": (S, [H, c_int32_p, c_size_t, c_double_p, c_size_t]),
    "smap_map_copy_image_positions": (S, [H, c_double_p, c_size_t]),
    "smap_map_evaluate": (S, [H, c_int32_p, c_double_p, c_size_t, c_int32_p, c_double_p]),
    "smap_map_evaluate_inverse": (S, [H, c_int32_p, c_double_p, c_size_t, c_int32_p, c_double_p]),
    "smap_map_quality": (S, [H, POINTER(MapQualityInfo)]),
    "smap_map_triangle_dilatation": (S, [H, c_int32, c_double_p, c_size_t]),
    "smap_map_refined_image": (S, [H, c_double, c_int32, c_double, handle_p, POINTER(RefinedImageInfo)]),
    "smap_map_history_count": (S, [H, c_size_t_p]),
    "smap_map_copy_history": (S, [H, c_double_p, c_size_t]),
    "smap_map_loop_count": (S, [H, c_int32, c_size_t_p]),
    "smap_map_loop_length": (S, [H, c_int32, c_size_t, c_size_t_p]),
    "smap_map_copy_loop": (S, [H, c_int32, c_size_t, c_int32_p, c_size_t]),
    "smap_map_copy_face_pants": (S, [H, c_int32, c_int32_p, c_size_t]),
    "smap_map_tables_json": (S, [H, POINTER(c_char_p)]),
    "smap_map_report_json": (S, [H, POINTER(c_char_p)]),
    "smap_map_transfer_texture": (S, [H, handle_p]),
    "smap_map_bake_texture": (S, [H, c_int32, PROGRESS, c_void_p, handle_p]),
    "smap_map_transfer_vertex_values": (S, [H, c_double_p, c_size_t, c_size_t, c_double_p, c_size_t]),
    "smap_map_transfer_vertex_labels": (S, [H, c_int32_p, c_size_t, c_int32_p, c_size_t]),
    "smap_map_transfer_triangle_labels": (S, [H, c_int32_p, c_size_t, c_int32_p, c_size_t]),
    "smap_map_morph_positions": (S, [H, c_double, c_double_p, c_size_t]),
    "smap_map_morph_glb": (S, [H, c_void_p, c_size_t, c_size_t_p]),
    # volumetric maps
    "smap_volmap_options_default": (S, [POINTER(VolmapOptions)]),
    "smap_volmap_options_default_sized": (S, [POINTER(VolmapOptions), c_size_t]),
    "smap_volmap_create": (S, [H, POINTER(VolmapOptions), PROGRESS, c_void_p, handle_p]),
    "smap_volmap_create_with_sources": (S, [H, c_double_p, c_size_t, POINTER(VolmapOptions), PROGRESS,
                                            c_void_p, handle_p]),
    "smap_volmap_destroy": (None, [H]),
    "smap_volmap_get_info": (S, [H, POINTER(VolmapInfo)]),
    "smap_volmap_get_fit": (S, [H, POINTER(VolmapFit)]),
    "smap_volmap_copy_sources": (S, [H, c_double_p, c_size_t]),
    "smap_volmap_copy_collocation_points": (S, [H, c_double_p, c_size_t]),
    "smap_volmap_solve": (S, [H, c_double_p, c_size_t]),
    "smap_volmap_solve_mesh": (S, [H, H]),
    "smap_volmap_solve_surface_map": (S, [H, H]),
    "smap_volmap_solve_values": (S, [H, c_double_p, c_size_t, c_size_t]),
    "smap_volmap_evaluate": (S, [H, c_double_p, c_size_t, c_double_p, c_size_t, c_double_p, c_size_t]),
    "smap_volmap_measure_options_default": (S, [POINTER(VolmapMeasureOptions)]),
    "smap_volmap_measure_options_default_sized": (S, [POINTER(VolmapMeasureOptions), c_size_t]),
    "smap_volmap_measure": (S, [H, POINTER(VolmapMeasureOptions), POINTER(VolmapMeasures)]),
    "smap_volmap_sequence_energies": (S, [H, c_double_p, c_size_t, c_size_t, POINTER(VolmapMeasureOptions),
                                          PROGRESS, c_void_p, c_double_p, c_double_p, c_size_t]),
    "smap_volmap_slice_png": (S, [H, c_int32, c_double, c_int32, c_int32, POINTER(VolmapMeasureOptions),
                                  c_void_p, c_size_t, c_size_t_p]),
    "smap_volmap_texture_slice_png": (S, [H, H, c_int32, c_double, c_int32, c_void_p, c_size_t, c_size_t_p]),
    "smap_volmap_samples_ply": (S, [H, POINTER(VolmapMeasureOptions), c_void_p, c_size_t, c_size_t_p]),
    "smap_volmap_remesh_file": (S, [H, c_char_p, c_char_p, c_size_t_p]),
    "smap_volmap_transfer_grid": (S, [H, c_double_p, c_size_t, c_double_p, c_int32_p, c_double_p, c_double_p,
                                      c_double_p, c_size_t]),
    # curve signatures, curve matching, shape comparison
    "smap_signature_options_default": (S, [POINTER(SignatureOptions)]),
    "smap_signature_options_default_sized": (S, [POINTER(SignatureOptions), c_size_t]),
    "smap_signature_distance_options_default": (S, [POINTER(SignatureDistanceOptions)]),
    "smap_signature_distance_options_default_sized": (S, [POINTER(SignatureDistanceOptions), c_size_t]),
    "smap_shape_distance_options_default": (S, [POINTER(ShapeDistanceOptions)]),
    "smap_shape_distance_options_default_sized": (S, [POINTER(ShapeDistanceOptions), c_size_t]),
    "smap_signature_compute": (S, [H, c_int32_p, c_size_t, POINTER(SignatureOptions), PROGRESS, c_void_p,
                                   handle_p]),
    "smap_signature_create_polyline": (S, [H, c_int32_p, c_int32_p, c_double_p, c_size_t, POINTER(SignatureOptions),
                                           PROGRESS, c_void_p, handle_p]),
    "smap_signature_curve_point_count": (S, [H, c_size_t_p]),
    "smap_signature_curve_angles": (S, [H, c_double_p, c_double_p, c_size_t]),
    "smap_signature_from_samples": (S, [c_double_p, c_size_t, handle_p]),
    "smap_signature_destroy": (None, [H]),
    "smap_signature_get_info": (S, [H, POINTER(SignatureInfo)]),
    "smap_signature_samples": (S, [H, c_double_p, c_size_t]),
    "smap_signature_density": (S, [H, c_double_p, c_size_t]),
    "smap_signature_distance": (S, [H, H, POINTER(SignatureDistanceOptions), POINTER(SignatureFit)]),
    "smap_signature_distance_samples": (S, [c_double_p, c_double_p, c_size_t, POINTER(SignatureDistanceOptions),
                                            POINTER(SignatureFit)]),
    "smap_match_curves": (S, [POINTER(c_void_p), c_size_t, POINTER(c_void_p), c_size_t,
                              POINTER(SignatureDistanceOptions), c_double_p, c_size_t, c_int32_p, c_size_t,
                              c_double_p]),
    "smap_assignment_solve": (S, [c_double_p, c_size_t, c_size_t, c_int32_p, c_size_t, c_double_p]),
    "smap_plane_section": (S, [H, c_int32, c_int32_p, c_size_t, c_size_t_p]),
    "smap_shape_distance": (S, [H, H, POINTER(ShapeDistanceOptions), PROGRESS, c_void_p,
                                POINTER(ShapeDistanceReport)]),
    "smap_representation_create": (S, [H, POINTER(ShapeDistanceOptions), PROGRESS, c_void_p, POINTER(c_void_p)]),
    "smap_representation_destroy": (None, [H]),
    "smap_representation_genus": (S, [H, c_int32_p]),
    "smap_representation_distance": (S, [H, H, POINTER(ShapeDistanceOptions), POINTER(ShapeDistanceReport)]),
    "smap_decomposition_options_default": (S, [POINTER(DecompositionOptions)]),
    "smap_decomposition_options_default_sized": (S, [POINTER(DecompositionOptions), c_size_t]),
    "smap_decomposition_create": (S, [H, POINTER(DecompositionOptions), PROGRESS, c_void_p, POINTER(c_void_p)]),
    "smap_decomposition_destroy": (None, [H]),
    "smap_decomposition_pants_count": (S, [H, c_size_t_p]),
    "smap_decomposition_cycle_count": (S, [H, c_size_t_p]),
    "smap_decomposition_cycle_info": (S, [H, c_size_t, POINTER(CycleInfo)]),
    "smap_decomposition_copy_cycle": (S, [H, c_size_t, c_int32_p, c_size_t]),
    "smap_decomposition_pants_cycles": (S, [H, c_size_t, c_int32_p]),
    "smap_decomposition_copy_face_pants": (S, [H, c_int32_p, c_size_t]),
    "smap_decomposition_mesh": (S, [H, POINTER(c_void_p)]),
    "smap_decomposition_report_json": (S, [H, POINTER(c_char_p)]),
}


def candidate_paths() -> list[str]:
    """Where the library is looked for, first match wins."""
    here = Path(__file__).resolve().parent
    unresolved = Path(os.path.abspath(__file__)).parent
    found: list[str] = []
    env = os.environ.get(LIBRARY_ENV)
    if env:
        found.append(env)
    try:  # written into the installed package by cmake --install
        from ._installed import LIBRARY_DIR
    except ImportError:
        pass
    else:
        installed = Path(LIBRARY_DIR) if os.path.isabs(LIBRARY_DIR) else unresolved / LIBRARY_DIR
        found += [os.path.normpath(installed / name) for name in _SONAMES]
    for package_dir in dict.fromkeys([unresolved, here]):
        for folder in (
            package_dir,  # copied in beside the package
            package_dir.parent.parent,  # the build tree: BUILD/python/smap -> BUILD/libsmap.so
            package_dir.parent.parent / "build-release",  # the source tree: python/smap -> build-release
        ):
            found += [str(folder / name) for name in _SONAMES]
    return found


def _open() -> ctypes.CDLL:
    env = os.environ.get(LIBRARY_ENV)
    if env and not os.path.exists(env):
        raise ImportError(f"{LIBRARY_ENV}={env}: no such file")
    for path in candidate_paths():
        if os.path.exists(path):
            return ctypes.CDLL(path)
    system = ctypes.util.find_library("smap")
    if system:
        return ctypes.CDLL(system)
    raise ImportError("libsmap.so not found: set " + LIBRARY_ENV + " to its path, or install smap "
                      "(looked in: " + ", ".join(dict.fromkeys(os.path.dirname(p) for p in candidate_paths())) + ")")


def _declare(lib: ctypes.CDLL) -> None:
    for name, (restype, argtypes) in SIGNATURES.items():
        function = getattr(lib, name)
        function.restype = restype
        function.argtypes = argtypes


def _check_version(lib: ctypes.CDLL) -> None:
    number = lib.smap_version()
    found = (number // 10000, number // 100 % 100, number % 100)
    # Later 0.x releases accept the option structs of earlier headers (smap.h's conventions).
    if found[0] != PACKAGE_VERSION[0] or found[1] < PACKAGE_VERSION[1]:
        raise ImportError(f"libsmap {found[0]}.{found[1]}.{found[2]} at {lib._name} does not serve this "
                          f"package, which needs {PACKAGE_VERSION[0]}.{PACKAGE_VERSION[1]} or a later "
                          f"{PACKAGE_VERSION[0]}.x")


def _check_struct_sizes(lib: ctypes.CDLL) -> None:
    number = lib.smap_version()
    if number // 100 != PACKAGE_VERSION[0] * 100 + PACKAGE_VERSION[1]:
        return  # a later library reports its own, larger sizes
    # The library's struct is the largest size its _sized call accepts (the others are earlier
    # headers'): probed up to four times this package's size, in steps of the struct's alignment.
    for struct, default_name in OPTIONS_DEFAULTS.items():
        size, step = ctypes.sizeof(struct), ctypes.alignment(struct)
        scratch = ctypes.cast(ctypes.create_string_buffer(4 * size), POINTER(struct))
        sized = getattr(lib, default_name + "_sized")
        accepted = [n for n in range(step, 4 * size + 1, step) if sized(scratch, n) == 0]
        if not accepted or accepted[-1] != size:
            found = accepted[-1] if accepted else "no"
            raise ImportError(f"{struct.__name__}: the library's struct has {found} bytes, this package's {size}")


def load() -> ctypes.CDLL:
    lib = _open()
    _declare(lib)
    _check_version(lib)
    _check_struct_sizes(lib)
    return lib


lib = load()
