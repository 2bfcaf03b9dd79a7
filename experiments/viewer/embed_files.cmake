# Build-time embedding of the viewer page's files: writes a .cpp defining pageAssets() (page_assets.hpp)
# with each file as a byte array, so the trussmorph binary needs no files at run time. ASSETS must list
# the files in the order of PageAssets' fields.
#   cmake -DOUTPUT=page_assets.cpp "-DASSETS=html=page.html|css=page.css|..." -P embed_files.cmake
cmake_minimum_required(VERSION 3.25)

string(REPLACE "|" ";" ASSETS "${ASSETS}")
set(body "")
set(fields "")
foreach(asset IN LISTS ASSETS)
  string(FIND "${asset}" "=" eq)
  string(SUBSTRING "${asset}" 0 ${eq} name)
  math(EXPR from "${eq} + 1")
  string(SUBSTRING "${asset}" ${from} -1 path)
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "embed_files.cmake: ${path} does not exist (the viewer's page needs it; see setup.sh PACKAGES)")
  endif()
  file(READ "${path}" hex HEX)
  string(LENGTH "${hex}" digits)
  if(digits EQUAL 0)
    message(FATAL_ERROR "embed_files.cmake: ${path} is empty")
  endif()
  string(REGEX REPLACE "([0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f])" "\\1\n" hex "${hex}")
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
  string(APPEND body "// ${path}\nconst unsigned char k_${name}[] = {\n${bytes}};\n\n")
  string(APPEND fields "      text(k_${name}, sizeof k_${name}),\n")
endforeach()

file(WRITE "${OUTPUT}.new"
"// Generated at build time by experiments/viewer/embed_files.cmake; do not edit.
#include \"experiments/viewer/page_assets.hpp\"

namespace trussmorph::viewer {

namespace {

std::string_view text(const unsigned char* bytes, std::size_t size) {
  return {reinterpret_cast<const char*>(bytes), size};
}

${body}}  // namespace

PageAssets pageAssets() {
  return PageAssets{
${fields}  };
}

}  // namespace trussmorph::viewer
")
file(RENAME "${OUTPUT}.new" "${OUTPUT}")
