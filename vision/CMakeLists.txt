# Photo → sketch: face landmarks, alignment, parsing masks and the classical synthesizer; in
# segmentation/, a learned person segmentation run by a small TFLite interpreter of our own; in dnn/,
# the AdaIN synthesis network run on oneDNN for drawing. The networks' libtorch side
# (training, the reference runtime, the eyebrow network) is the separate library in synthesis/.
add_library(aisketch_vision STATIC
  adain_model_data.cpp
  catmull_rom.cpp
  dlib_model_cache.cpp
  dnn/conv_chain.cpp
  dnn/dnn_adain_synthesizer.cpp
  face_alignment.cpp
  face_landmarks.cpp
  face_parsing.cpp
  landmark_parser.cpp
  memory_reuse.cpp
  mouth_line.cpp
  hair_strands.cpp
  portrait_masks.cpp
  photo_padding.cpp
  portrait_pipeline.cpp
  safetensors_reader.cpp
  safetensors_writer.cpp
  photo_brows.cpp
  photo_eyes.cpp
  structure_tensor.cpp
  style_sketch.cpp
  synthesis_frame.cpp
  sketch_postprocess.cpp
  face_outline.cpp
  segmentation/selfie_segmenter.cpp
  segmentation/tflite_interpreter.cpp
  segmentation/tflite_kernels.cpp
  segmentation/tflite_model.cpp
  xdog_synthesizer.cpp)
target_link_libraries(aisketch_vision
  PUBLIC aisketch_io opencv_core opencv_imgproc
  PRIVATE Threads::Threads nlohmann_json::nlohmann_json dlib::dlib aisketch_dnnl)
aisketch_warnings(aisketch_vision)
set_target_properties(aisketch_vision PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Agreement of a sketch with a reference (ECC registration, centre-line F): the benchmarks' and tests'
# measure, kept out of the binary so it does not load opencv_video and the libraries behind it.
add_library(aisketch_vision_eval STATIC sketch_agreement.cpp sketch_parts.cpp)
target_link_libraries(aisketch_vision_eval PUBLIC aisketch_core opencv_core PRIVATE opencv_imgproc opencv_video)
aisketch_warnings(aisketch_vision_eval)
