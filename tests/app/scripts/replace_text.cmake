# cmake -P helper: copies IN to OUT with the first occurrence of FROM replaced by TO (fails when
# FROM is absent).   cmake -DIN=a -DOUT=b -DFROM=x -DTO=y -P replace_text.cmake
file(READ ${IN} text)
string(FIND "${text}" "${FROM}" at)
if(at LESS 0)
  message(FATAL_ERROR "${IN}: '${FROM}' not found")
endif()
string(LENGTH "${FROM}" n)
string(SUBSTRING "${text}" 0 ${at} head)
math(EXPR rest "${at} + ${n}")
string(SUBSTRING "${text}" ${rest} -1 tail)
file(WRITE ${OUT} "${head}${TO}${tail}")
