# cmake -DIN=file -DOUT=file.c -DNAME=symbol -P embed.cmake: a file as a NUL-terminated C array,
# so the plugin carries its default data and still works when moved away from the source tree.
file(READ "${IN}" _hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," _arr "${_hex}")
string(REGEX REPLACE "(0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,)" "\\1\n" _arr "${_arr}")
file(WRITE "${OUT}" "/* generated from ${IN} by embed.cmake */\nextern const char ${NAME}[];\nconst char ${NAME}[] = {\n${_arr}0x00};\n")
