# Writes a text file into a C++ source as one string constant, at build time:
#   cmake -DIN=page.html -DOUT=page.cc -DNAMESPACE=rw::station -DSYMBOL=kName -P RwEmbedText.cmake
# The text goes in a raw string literal, so it must not contain ")rw_embed".
file(READ "${IN}" content)
string(FIND "${content}" ")rw_embed" bad)
if(NOT bad EQUAL -1)
  message(FATAL_ERROR "${IN} contains \")rw_embed\", which would end the string")
endif()
file(WRITE "${OUT}"
  "// Generated from ${IN} by cmake/RwEmbedText.cmake; do not edit.\n"
  "namespace ${NAMESPACE} {\n"
  "extern const char* const ${SYMBOL};\n"
  "const char* const ${SYMBOL} = R\"rw_embed(${content})rw_embed\";\n"
  "}  // namespace ${NAMESPACE}\n")
