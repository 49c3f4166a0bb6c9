#pragma once
// The bodies of the libFuzzer targets (README.md): one call per input, each returning normally
// when featureatlas handled the input as it promises (a result that passes the checks below, or
// one of its typed errors with a message naming the input) and aborting otherwise. Anything else
// that escapes (std::out_of_range, a YAML exception, std::bad_alloc) is an uncaught exception,
// which libFuzzer and the corpus replay test report as a failure: the CLI would have printed
// "internal error" for it.
//
// They live in a library of their own so that tests/fuzz_corpus_test.cpp replays the committed
// corpus through the very same code in the normal build, where there is no libFuzzer.

#include <string_view>

namespace fa::fuzz {

//! Parses `bytes` as a mesh file of `format` ("obj", "off", "ply", "stl") and validates and
//! repairs the result; checks that the repaired mesh's indices and maps are in range and that it
//! and the faces set aside hold every readable face record.
void mesh_reader(std::string_view format, std::string_view bytes);

//! `bytes` as a pipeline configuration (YAML text): loaded, checked by constructing every stage,
//! and turned into a run's options.
void configuration(std::string_view bytes);

//! `bytes` as an experiment file beside a tiny mesh (`mesh.obj`) in a scratch folder: loaded,
//! expanded into runs, and each of the first runs' configuration built.
void experiment(std::string_view bytes);

//! `bytes` as an OBJ of at most 64 vertices and 64 faces (larger inputs are skipped), unwrapped
//! with the built-in configuration on one thread; the atlas is checked: every triangle of every
//! readable face record in it, in input order, every UV in [0,1]², indices in range.
void unwrap_tiny(std::string_view bytes);

}  // namespace fa::fuzz
