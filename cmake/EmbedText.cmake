# Script mode: writes OUTPUT, a C++ source whose function SYMBOL() returns the text of INPUT.
file(READ "${INPUT}" content)
# A raw string literal cannot hold its own delimiter; the data files never contain it.
string(FIND "${content}" ")sappo_embed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter")
endif()
file(WRITE "${OUTPUT}.tmp" "// Generated from ${INPUT}; do not edit.\nnamespace sappo::embedded {\nconst char* ${SYMBOL}() {\n  return R\"sappo_embed(${content})sappo_embed\";\n}\n}  // namespace sappo::embedded\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
