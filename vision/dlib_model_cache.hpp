// dlib's face models, loaded fast from a per-user cache. dlib builds its frontal face detector by
// entropy-decoding a compressed string and reads the 68-landmark model's 16 M floats one compact
// integer at a time: together, when this came in, about half of a cold `draw` before anything else
// could run (bench_cold_draw). The first load writes both in a raw form (the detector in
// dlib's own uncompressed serialization, 155 kB; the shape predictor's floats as bytes, about 65 MB)
// under the cache folder, keyed by dlib's version and the model file's size and modification time;
// later processes read them back in a few tens of milliseconds, bit for bit the same models.
// An empty cache folder, or one that cannot be written, only means the slow load every time.
#pragma once

#include <string>

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>

namespace aisketch {

dlib::frontal_face_detector load_face_detector(const std::string& cache_dir);

// Throws InputError when `path` cannot be read as a shape predictor.
dlib::shape_predictor load_shape_predictor(const std::string& path, const std::string& cache_dir);

// The raw form alone, for the tests: write `sp` to `file`, read it back (false when the file is not a
// complete raw shape predictor).
bool write_raw_shape_predictor(const dlib::shape_predictor& sp, const std::string& file);
bool read_raw_shape_predictor(const std::string& file, dlib::shape_predictor& sp);

}  // namespace aisketch
