#pragma once
/// The plugin ABI of Quicksand: a plugin is loaded only when its ABI version and build tag equal
/// the core's. The build tag is expanded in the translation unit that builds the plugin's
/// descriptor, so it records how the plugin itself was compiled.

/// Bump on any change to a public interface, the descriptor or the registrar.
#define QUICKSAND_ABI_VERSION 5u  // 5 (issue 17): RunContext::events (run_events.hpp, FailureNews), AnalysisProbe::publishes_failure_windows/has_snapshots/snapshot; 4 (issue 16): RunContext output files, AnalysisProbe::check, io::BinaryReader over bounded bytes (checked counts), NeighbourList::restore(in, particles, walls), ContactModel::max_stable_time_step, ParticleSource::count, BoundaryController::drives_base_pressure, config/json_reader.hpp (the one JSON reader), NeighbourList::build throws RunDiverged, grid_layout throws ParameterError; 2: AnalysisProbe::save/restore, PairList::generation; 3: ContactView::dashpot_velocity, ContactModel::check, FluidGrid::one_way and ::periodic, the pair lists' sliding flag and F_t vector

#ifndef QUICKSAND_MARCH
#define QUICKSAND_MARCH "unspecified"
#endif

#define QUICKSAND_STRINGIFY_IMPL(x) #x
#define QUICKSAND_STRINGIFY(x) QUICKSAND_STRINGIFY_IMPL(x)

#if defined(__clang__)
#define QUICKSAND_COMPILER \
  "clang-" QUICKSAND_STRINGIFY(__clang_major__) "." QUICKSAND_STRINGIFY(__clang_minor__)
#elif defined(__GNUC__)
#define QUICKSAND_COMPILER "gcc-" QUICKSAND_STRINGIFY(__GNUC__) "." QUICKSAND_STRINGIFY(__GNUC_MINOR__)
#else
#define QUICKSAND_COMPILER "unknown-compiler"
#endif

#include <cstddef>  // defines the standard library's version macros
#if defined(_GLIBCXX_RELEASE)
#define QUICKSAND_STDLIB "libstdc++-" QUICKSAND_STRINGIFY(_GLIBCXX_RELEASE)
#elif defined(_LIBCPP_VERSION)
#define QUICKSAND_STDLIB "libc++-" QUICKSAND_STRINGIFY(_LIBCPP_VERSION)
#else
#define QUICKSAND_STDLIB "unknown-stdlib"
#endif

#if defined(__AVX512F__)
#define QUICKSAND_SIMD "avx512"
#elif defined(__AVX2__)
#define QUICKSAND_SIMD "avx2"
#elif defined(__AVX__)
#define QUICKSAND_SIMD "avx"
#else
#define QUICKSAND_SIMD "sse2"
#endif

/// Compiler, standard library, C++ standard, scalar type and -march of this translation unit.
#define QUICKSAND_BUILD_TAG                                                                    \
  QUICKSAND_COMPILER ";" QUICKSAND_STDLIB ";c++" QUICKSAND_STRINGIFY(__cplusplus) ";scalar=double" \
                     ";march=" QUICKSAND_MARCH ";simd=" QUICKSAND_SIMD
