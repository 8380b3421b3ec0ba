# cmake -DOUT=file.c -DDIR=host/library -P embed_assets.cmake: library.js and library.css as C
# byte arrays (hk_library_js[], hk_library_css[] and their _len), so the one `hanimkit` binary
# carries the site's script and style.
set(_c "/* generated from host/library by embed_assets.cmake; do not edit */\n#include <stddef.h>\n")
foreach(_name js css)
  file(READ "${DIR}/library.${_name}" _hex HEX)
  string(LENGTH "${_hex}" _n)
  math(EXPR _len "${_n} / 2")
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," _bytes "${_hex}")
  string(APPEND _c "const unsigned char hk_library_${_name}[] = {${_bytes}0};\n")
  string(APPEND _c "const size_t hk_library_${_name}_len = ${_len};\n")
endforeach()
file(WRITE "${OUT}.tmp" "${_c}")
file(RENAME "${OUT}.tmp" "${OUT}")
