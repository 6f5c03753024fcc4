# fullback_dataset: the kick-decision dataset (docs/dataset.md). The writer is the plugin host's
# kick observer: one row per kick the kick plugin decides, features from the WM (sdk/features),
# labels from the decision, .npy files flushed in batches. The reader serves fullback-dataset.
add_library(fullback_dataset STATIC
  src/npy_file.cpp
  src/dataset_writer.cpp
  src/dataset_reader.cpp
)
target_include_directories(fullback_dataset PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_dataset PUBLIC fullback_plugin_host fullback_sdk PRIVATE fullback_warnings)
