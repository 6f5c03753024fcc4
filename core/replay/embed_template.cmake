# Writes the page template into a C++ source (run at build time, so an edit of the template
# rebuilds the tool): cmake -DIN=template.html -DOUT=replay_template.cpp -P embed_template.cmake
file(READ ${IN} text)
string(FIND "${text}" ")FBTPL\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )FBTPL\"")
endif()
file(WRITE ${OUT}.tmp "// Generated from ${IN} by embed_template.cmake; do not edit.\n"
  "#include <fullback/replay/replay_page.h>\n\n"
  "namespace fullback::replay {\n"
  "std::string_view replay_template() {\n"
  "  static constexpr char kTemplate[] = R\"FBTPL(${text})FBTPL\";\n"
  "  return {kTemplate, sizeof kTemplate - 1};\n"
  "}\n"
  "}  // namespace fullback::replay\n")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
