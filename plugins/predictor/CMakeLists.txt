# Predictors. Switching models is a one-line TOML edit (the weights file), no rebuild.
#  linear: a linear map of ball and self from a small text file.
#  dnn:    a dense network (fullback-dnn or CppDNN weight files) on the runtime below.
fullback_add_plugin(linear KIND predictor SOURCES linear_predictor.cpp)

# fullback_dnn: the network runtime (dense layers, float32, Eigen, AVX2+FMA chosen at run time)
# and the weight file readers. Static and position-independent: linked into the dnn plugin,
# fullback-plugin (info, eval-dnn), the tests and the benchmark.
add_library(fullback_dnn STATIC
  dnn/src/activation.cpp
  dnn/src/network.cpp
  dnn/src/kernel_generic.cpp
  dnn/src/kernel_avx2.cpp
  dnn/src/model.cpp)
target_include_directories(fullback_dnn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/dnn/include)
target_link_libraries(fullback_dnn PUBLIC Fullback::sdk PRIVATE Eigen3::Eigen fullback_warnings)
set_target_properties(fullback_dnn PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

fullback_add_plugin(dnn KIND predictor SOURCES dnn_predictor.cpp LINK fullback_dnn)
