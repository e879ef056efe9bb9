# The command line: no arguments renders the default scene and prints the PNG's path; bad
# flags and files fail with a one-line error, a non-zero exit and no file left behind.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${TABLESHADE}" WORKING_DIRECTORY "${WORK_DIR}"
  RESULT_VARIABLE result OUTPUT_VARIABLE printed OUTPUT_STRIP_TRAILING_WHITESPACE)
if(result OR NOT EXISTS "${printed}" OR NOT printed STREQUAL "${WORK_DIR}/tableshade-default.png")
  message(FATAL_ERROR "default run: exit ${result}, printed '${printed}'")
endif()
file(WRITE "${WORK_DIR}/empty.ply" "")
file(WRITE "${WORK_DIR}/garbage.stl" "solid nothing\nfacet normal x y z\n")
file(WRITE "${WORK_DIR}/mesh.xyz" "1 2 3\n")
set(cases
  "render;${MESH};--size;0x10"
  "render;${MESH};--size;banana"
  "render;${MESH};--specular-power;200"
  "render;${MESH};--color;1,2"
  "render;${MESH};--lights;0"
  "render;${MESH};--model;phong"
  "render;${MESH};--multisamples;17"
  "render;${MESH};--multisamples;-1"
  "render;${MESH};--multisamples;four"
  "render;${MESH};--bogus"
  "render;${MESH};--compare;--native"
  "render;${MESH};--stats;${WORK_DIR}/stats.txt;--native"
  "render;${MESH};-o"
  "render"
  "render;${WORK_DIR}/missing.ply"
  "render;${WORK_DIR}"
  "render;${WORK_DIR}/empty.ply"
  "render;${WORK_DIR}/garbage.stl"
  "render;${WORK_DIR}/mesh.xyz"
  "frobnicate")
foreach(case IN LISTS cases)
  string(REPLACE "|" ";" arguments "${case}")
  execute_process(COMMAND "${TABLESHADE}" ${arguments} -o "${WORK_DIR}/bad.png"
    RESULT_VARIABLE result ERROR_VARIABLE error OUTPUT_QUIET)
  string(STRIP "${error}" error)
  if(NOT result OR EXISTS "${WORK_DIR}/bad.png" OR NOT error MATCHES "^tableshade: [^\n]*$")
    message(FATAL_ERROR "'${case}' should fail with one line: exit ${result}, '${error}'")
  endif()
endforeach()
# Not regular files: VTK's reader would wait on a pipe until a writer came, and seeks.
execute_process(COMMAND mkfifo "${WORK_DIR}/pipe.vtk")
foreach(special "${WORK_DIR}/pipe.vtk" /dev/zero)
  execute_process(COMMAND "${TABLESHADE}" render "${special}" -o "${WORK_DIR}/bad.png" TIMEOUT 60
    RESULT_VARIABLE result ERROR_VARIABLE error OUTPUT_QUIET)
  if(NOT result EQUAL 2 OR NOT error MATCHES "^tableshade: cannot read '[^']*': it is not a regular file \\((a pipe|a device)\\)\n$")
    message(FATAL_ERROR "${special} should be refused: exit ${result}, '${error}'")
  endif()
endforeach()
execute_process(COMMAND "${TABLESHADE}" render "${MESH}" -o "${WORK_DIR}/no/such/dir/x.png"
  RESULT_VARIABLE result ERROR_VARIABLE error)
if(NOT result OR NOT error MATCHES "cannot write")
  message(FATAL_ERROR "unwritable output should fail: exit ${result}, '${error}'")
endif()
# --compare: both shadings in one process, their medians and the median ratio; the pass's image.
execute_process(COMMAND "${TABLESHADE}" render "${MESH}" --size 160x90 --frames 3 --compare
  -o "${WORK_DIR}/compare.png" RESULT_VARIABLE result ERROR_VARIABLE error OUTPUT_QUIET)
if(result OR NOT EXISTS "${WORK_DIR}/compare.png" OR NOT error MATCHES
    "compare 160x90, 3 frame pairs: pass median frame [0-9.]+ ms, native median frame [0-9.]+ ms, median ratio [0-9.]+ \\(G-buffer [0-9.]+")
  message(FATAL_ERROR "--compare: exit ${result}, '${error}'")
endif()
# diff: identical images pass, different ones fail the limits with exit 1.
get_filename_component(data "${MESH}" DIRECTORY)
set(baselines "${data}/baselines")
execute_process(COMMAND "${TABLESHADE}" diff "${baselines}/headlight.png" "${baselines}/headlight.png"
  --max 0 --within1 100 RESULT_VARIABLE result OUTPUT_VARIABLE printed)
if(result OR NOT printed MATCHES "max difference 0/255, 100.000%")
  message(FATAL_ERROR "diff of an image with itself: exit ${result}, '${printed}'")
endif()
execute_process(COMMAND "${TABLESHADE}" diff "${baselines}/headlight.png" "${baselines}/eight_lights.png"
  --max 2 --within1 99.5 RESULT_VARIABLE result OUTPUT_QUIET ERROR_QUIET)
if(NOT result EQUAL 1)
  message(FATAL_ERROR "diff of two different scenes should exit 1, got ${result}")
endif()
# WORK_DIR/NAME must render (exit 0, a PNG) with what it prints on stderr, stripped, matching
# STDERR_PATTERN.
function(expect_render name stderr_pattern)
  file(REMOVE "${WORK_DIR}/rendered.png")
  execute_process(COMMAND "${TABLESHADE}" render "${WORK_DIR}/${name}" --size 64x64
    -o "${WORK_DIR}/rendered.png" RESULT_VARIABLE result ERROR_VARIABLE error OUTPUT_QUIET)
  string(STRIP "${error}" error)
  if(result OR NOT EXISTS "${WORK_DIR}/rendered.png" OR NOT error MATCHES "${stderr_pattern}")
    message(FATAL_ERROR "${name} should render: exit ${result}, '${error}'")
  endif()
endfunction()
# Truncated binary PLY and STL files: the header promises more than the file holds. The counts
# are written with string(ASCII): a CMake string holds no zero byte and knows no \x escape.
file(WRITE "${WORK_DIR}/truncated.ply" "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nproperty float y\nproperty float z\nelement face 500\nproperty list uchar int vertex_indices\nend_header\nabcdefgh")
# The last list claims 0x7F7F7F7F items: a seek past the end succeeds, so only a check of the
# position against the size finds it (VTK's reader crashed on this file).
string(ASCII 127 127 127 127 hugeCount)
string(REPEAT "A" 36 threeVertices)
file(WRITE "${WORK_DIR}/huge_list.ply" "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n${threeVertices}${hugeCount}")
string(REPEAT "x" 80 stlHeader)
string(ASCII 1 1 1 1 triangleCount) # 16,843,009 triangles
file(WRITE "${WORK_DIR}/truncated.stl" "${stlHeader}${triangleCount} only a few bytes of triangles")
# ASCII PLY files that end early or claim a list no line holds (VTK's reader aborted on an
# assertion, or tried to allocate 4 billion items), and meshes whose cells name points the
# file does not have (vtkPolyDataNormals crashed on each of these four).
set(plyHeader "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n")
file(WRITE "${WORK_DIR}/truncated_ascii.ply" "${plyHeader}0 0 0\n1 0 0\n")
file(WRITE "${WORK_DIR}/huge_ascii_list.ply" "${plyHeader}0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n")
file(WRITE "${WORK_DIR}/point_out_of_range.ply" "${plyHeader}0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n")
file(WRITE "${WORK_DIR}/negative_point.ply" "${plyHeader}0 0 0\n1 0 0\n0 1 0\n3 0 1 -5\n")
file(WRITE "${WORK_DIR}/point_out_of_range.obj" "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
file(WRITE "${WORK_DIR}/point_out_of_range.vtk" "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 9\n")
file(WRITE "${WORK_DIR}/grid_point_out_of_range.vtk" "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 7\nCELL_TYPES 1\n10\n")
# A legacy VTK file declaring 30 points and holding 3: VTK only warns, and the mesh kept
# points it never read.
file(WRITE "${WORK_DIR}/truncated_points.vtk" "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET POLYDATA\nPOINTS 30 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n")
# VTK's own reason, without its source file, line and object address.
file(WRITE "${WORK_DIR}/two_vertex_face.obj" "v 0 0 0\nv 1 0 0\nf 1 2\n")
execute_process(COMMAND "${TABLESHADE}" render "${WORK_DIR}/two_vertex_face.obj"
  -o "${WORK_DIR}/bad.png" RESULT_VARIABLE result ERROR_VARIABLE error OUTPUT_QUIET)
string(STRIP "${error}" error)
if(NOT error STREQUAL "tableshade: cannot read '${WORK_DIR}/two_vertex_face.obj': Error reading file near line 3 while processing the 'f' command")
  message(FATAL_ERROR "two_vertex_face.obj: exit ${result}, '${error}'")
endif()
# An image of 100001^3 points: its surface (6e10 quads) would abort the surface filter.
file(WRITE "${WORK_DIR}/huge_image.vti" "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\"><ImageData WholeExtent=\"0 100000 0 100000 0 100000\" Origin=\"0 0 0\" Spacing=\"1 1 1\"><Piece Extent=\"0 100000 0 100000 0 100000\"></Piece></ImageData></VTKFile>\n")
# Headers declaring far more than their files hold: VTK's readers allocate it first and abort.
set(triangle "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points><Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray></Polys>")
file(WRITE "${WORK_DIR}/huge_declared.vtp" "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\"><PolyData><Piece NumberOfPoints=\"100000000000\" NumberOfPolys=\"1\">${triangle}</Piece></PolyData></VTKFile>\n")
file(WRITE "${WORK_DIR}/huge_declared.vtk" "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET POLYDATA\nPOINTS 100000000000 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n")
file(WRITE "${WORK_DIR}/huge_image_array.vti" "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\"><ImageData WholeExtent=\"0 100000 0 100000 0 100000\" Origin=\"0 0 0\" Spacing=\"1 1 1\"><Piece Extent=\"0 100000 0 100000 0 100000\"><PointData Scalars=\"s\"><DataArray type=\"Float32\" Name=\"s\" format=\"ascii\">1 2 3</DataArray></PointData></Piece></ImageData></VTKFile>\n")
# The same triangle, declared as it is, renders.
file(WRITE "${WORK_DIR}/triangle.vtp" "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\"><PolyData><Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">${triangle}</Piece></PolyData></VTKFile>\n")
expect_render(triangle.vtp "^$")
# Found by mutating small files (the before-and-after fuzzing run is in the commit): PLY headers
# VTK's reader crashes on, an ASCII PLY whose last line has no line end (it aborts), an OBJ
# face naming a texture coordinate the file lacks.
file(WRITE "${WORK_DIR}/no_z.ply" "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\npropertyoat z\nend_header\n0 0\n1 0\n0 1\n")
file(WRITE "${WORK_DIR}/no_indices.ply" "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indies\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
file(WRITE "${WORK_DIR}/no_last_line_end.ply" "${plyHeader}0 0 0\n1 0 0\n0 1 0\n3 0 1 2")
file(WRITE "${WORK_DIR}/missing_texture_coordinate.obj" "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3/1e30/1\n")
file(WRITE "${WORK_DIR}/mixed_references.obj" "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1/ 2//1 3//1\n")
# A binary PLY face naming point 16843009 of 3, and a legacy cell claiming 999999993 points in a
# block of 8: VTK's readers use both as they are and crashed.
string(ASCII 3 three)
string(ASCII 1 1 1 1 farPoint)
file(WRITE "${WORK_DIR}/binary_point_out_of_range.ply" "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n${threeVertices}${three}${farPoint}${farPoint}${farPoint}")
file(WRITE "${WORK_DIR}/cell_too_long.vtk" "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 2 8\n999999993 0 1 2\n3 0 2 3\n")
# The same legacy file whole, with point data, renders.
file(WRITE "${WORK_DIR}/two_triangles.vtk" "# vtk DataFile Version 3.0\nok\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 2 8\n3 0 1 2\n3 0 2 3\nPOINT_DATA 4\nSCALARS s float 1\nLOOKUP_TABLE default\n0 1 2 3\n")
expect_render(two_triangles.vtk "^$")
# From a review of the checks. Refused: lower-case legacy keywords (VTK takes any case) hiding a
# cell block that overruns; a negative texture coordinate reaching past the ones defined so far;
# a PLY element with items and no properties (VTK freed twice); a PLY comment longer than VTK's
# 4,096-byte line buffer.
file(WRITE "${WORK_DIR}/lower_case_cell_too_long.vtk" "# vtk DataFile Version 3.0\nbad\nascii\ndataset polydata\npoints 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\npolygons 2 8\n999999993 0 1 2\n3 0 2 3\n")
file(WRITE "${WORK_DIR}/negative_texture_coordinate.obj" "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/-2 2/-2 3/-2\nvt 1 1\n")
file(WRITE "${WORK_DIR}/items_without_properties.ply" "ply\nformat ascii 1.0\nelement junk 2147483647\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n")
string(REPEAT "x" 5000 longComment)
file(WRITE "${WORK_DIR}/long_comment.ply" "ply\nformat ascii 1.0\ncomment ${longComment}\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
# Rendered, as VTK reads them: lower-case keywords and a binary file announced in lower case, a
# FIELD array named LINES, a binary PLY whose last element is empty, an ASCII list count written
# 3.0, a header keyword PLY does not define.
file(WRITE "${WORK_DIR}/lower_case.vtk" "# vtk DataFile Version 3.0\nok\nascii\ndataset polydata\npoints 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\npolygons 2 8\n3 0 1 2\n3 0 2 3\n")
file(WRITE "${WORK_DIR}/field_named_lines.vtk" "# vtk DataFile Version 3.0\nok\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 2 8\n3 0 1 2\n3 0 2 3\nPOINT_DATA 4\nFIELD FieldData 1\nLINES 1 4 float\n0.5 1.5 2.5 3.5\n")
string(REPEAT "A" 48 fourVertices)
string(ASCII 3 1 2 3 oneFace)
file(WRITE "${WORK_DIR}/trailing_empty_element.ply" "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar uchar vertex_indices\nelement edge 0\nproperty int vertex1\nend_header\n${fourVertices}${oneFace}")
file(WRITE "${WORK_DIR}/float_list_count.ply" "${plyHeader}0 0 0\n1 0 0\n0 1 0\n3.0 0 1 2\n")
string(REPLACE "end_header" "material gold\nend_header" unknownKeywordHeader "${plyHeader}")
file(WRITE "${WORK_DIR}/unknown_keyword.ply" "${unknownKeywordHeader}0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
foreach(good lower_case.vtk field_named_lines.vtk trailing_empty_element.ply float_list_count.ply
    unknown_keyword.ply)
  expect_render(${good} "^$")
endforeach()
# --elevation-scalars on a mesh flat in y: no VTK error (vtkElevationFilter's "Bad vector").
# Also flat at y = 1e17, where y + 1 == y.
file(WRITE "${WORK_DIR}/flat_in_y.vtk" "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 0 1\nPOLYGONS 1 4\n3 0 1 2\n")
file(WRITE "${WORK_DIR}/flat_far_in_y.vtk" "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n0 1e17 0 1 1e17 0 0 1e17 1\nPOLYGONS 1 4\n3 0 1 2\n")
foreach(flat flat_in_y.vtk flat_far_in_y.vtk)
  file(REMOVE "${WORK_DIR}/rendered.png")
  execute_process(COMMAND "${TABLESHADE}" render "${WORK_DIR}/${flat}" --elevation-scalars
    --size 64x64 -o "${WORK_DIR}/rendered.png" RESULT_VARIABLE result ERROR_VARIABLE error OUTPUT_QUIET)
  if(result OR NOT EXISTS "${WORK_DIR}/rendered.png" OR NOT error STREQUAL "")
    message(FATAL_ERROR "${flat} --elevation-scalars should render quietly: exit ${result}, '${error}'")
  endif()
endforeach()
# A reader's warning that only drops a part prints one line and the mesh renders.
file(WRITE "${WORK_DIR}/mixed_faces.obj" "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1 3 4\n")
expect_render(mixed_faces.obj "^tableshade: warning: [^\n]*Skipping poly 2[^\n]*$")
# The same ASCII PLY, whole and with CRLF line ends, renders.
string(REPLACE "\n" "\r\n" crlfHeader "${plyHeader}")
file(WRITE "${WORK_DIR}/crlf.ply" "${crlfHeader}0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n")
expect_render(crlf.ply "^$")
# Mutants that crashed VTK (tests/fuzz/mesh-crashers): raw appended XML whose offsets block lost
# five bytes, so the last offset reads as 3.4e18 and the reader aborts allocating the
# connectivity (no check before reading sees it: the file is read in a child process, and its
# abort is reported); a binary 5.1 legacy file with a changed offset and a short block.
foreach(crasher appended_offsets_shifted.vtp binary_offsets_changed.vtk)
  execute_process(COMMAND "${TABLESHADE}" render "${CRASHERS}/${crasher}" -o "${WORK_DIR}/bad.png"
    RESULT_VARIABLE result ERROR_VARIABLE error OUTPUT_QUIET)
  string(STRIP "${error}" error)
  if(NOT result EQUAL 2 OR EXISTS "${WORK_DIR}/bad.png" OR
      NOT error MATCHES "^tableshade: cannot read '[^\n]*${crasher}': [^\n]*$")
    message(FATAL_ERROR "'${crasher}' should be refused with one line: exit ${result}, '${error}'")
  endif()
endforeach()
# A compressed array whose header declares 4294967295 blocks (inline base64, UInt32): VTK's
# parser sized the block list from it before reading the list (16.8 GB resident and 80 s for a
# 28 KB file). The timeout turns a return of that into a failure instead of a long wait.
file(WRITE "${WORK_DIR}/huge_block_count.vtp" "<VTKFile type=\"PolyData\" version=\"1.0\" header_type=\"UInt32\" compressor=\"vtkZLibDataCompressor\"><PolyData><Piece NumberOfPoints=\"4\" NumberOfPolys=\"0\"><Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">/////wCAAAAwAAAAFAAAAA==eF5jYGBgAAAABQAB</DataArray></Points></Piece></PolyData></VTKFile>\n")
execute_process(COMMAND "${TABLESHADE}" render "${WORK_DIR}/huge_block_count.vtp" -o "${WORK_DIR}/bad.png"
  TIMEOUT 60 RESULT_VARIABLE result ERROR_VARIABLE error OUTPUT_QUIET)
if(NOT result EQUAL 2 OR NOT error MATCHES "an unnamed array declares 4294967295 compressed blocks, more than the [0-9]+ bytes after it can hold\n$")
  message(FATAL_ERROR "huge_block_count.vtp should be refused before reading: exit ${result}, '${error}'")
endif()
# VTK 5.1 legacy files keep offsets apart from the connectivity, and VTK takes them as they are
# (vtkPolyData's bounds ran past the connectivity): offsets out of order or past the
# connectivity, and a binary block cut short (VTK only warns, and keeps what it did not read).
set(legacy51 "# vtk DataFile Version 5.1\nx\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 3 6\nOFFSETS vtktypeint64\n@OFFSETS@\nCONNECTIVITY vtktypeint64\n0 1 2 0 2 3\n")
string(REPLACE "@OFFSETS@" "0 4 3" legacyOutOfOrder "${legacy51}")
string(REPLACE "@OFFSETS@" "0 3 60" legacyPastEnd "${legacy51}")
string(REPLACE "@OFFSETS@" "0 3 6" legacyGood "${legacy51}")
file(WRITE "${WORK_DIR}/offsets_out_of_order.vtk" "${legacyOutOfOrder}")
file(WRITE "${WORK_DIR}/offsets_past_connectivity.vtk" "${legacyPastEnd}")
file(WRITE "${WORK_DIR}/two_triangles_51.vtk" "${legacyGood}")
expect_render(two_triangles_51.vtk "^$")
string(REPEAT "A" 36 threePoints)
file(WRITE "${WORK_DIR}/binary_cut_short.vtk" "# vtk DataFile Version 5.1\nx\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n${threePoints}\nPOLYGONS 2 3\nOFFSETS vtktypeint64\nAAAA")
# Unstructured cells with fewer points than their type reads: vtkDataSetSurfaceFilter read past
# a hexahedron of 3 points, a Lagrange tetrahedron of 3 points failed an assertion. A polyhedron
# whose face names point 9 of 8, or whose faces start before the face stream, crashed too.
set(gridStart "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\"><UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"1\"><Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1</DataArray></Points><Cells>")
set(gridEnd "</Cells></Piece></UnstructuredGrid></VTKFile>\n")
function(write_grid name connectivity type faces faceOffsets)
  set(cells "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">${connectivity}</DataArray>")
  string(REPLACE " " ";" ids "${connectivity}")
  list(LENGTH ids count)
  string(APPEND cells "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">${count}</DataArray>")
  string(APPEND cells "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">${type}</DataArray>")
  if(faces)
    string(APPEND cells "<DataArray type=\"Int64\" Name=\"faces\" format=\"ascii\">${faces}</DataArray>")
    string(APPEND cells "<DataArray type=\"Int64\" Name=\"faceoffsets\" format=\"ascii\">${faceOffsets}</DataArray>")
  endif()
  file(WRITE "${WORK_DIR}/${name}" "${gridStart}${cells}${gridEnd}")
endfunction()
set(cubeFaces "6 4 0 3 2 1 4 4 5 6 7 4 0 1 5 4 4 1 2 6 5 4 2 3 7 6 4 3 0 4 7")
string(REPLACE "6 4 0 3 2 1" "6 4 0 9 2 1" farFace "${cubeFaces}")
write_grid(hexahedron_of_three.vtu "0 1 2" 12 "" "")
write_grid(lagrange_tetrahedron_of_three.vtu "0 1 2" 71 "" "")
write_grid(polyhedron_face_out_of_range.vtu "0 1 2 3 4 5 6 7" 42 "${farFace}" 31)
write_grid(polyhedron_faces_before_stream.vtu "0 1 2 3 4 5 6 7" 42 "${cubeFaces}" -1)
# Rendered: the cube as a polyhedron, as a hexahedron, as a hexahedron with a ninth point VTK
# does not read, and as a Lagrange hexahedron of order 1.
write_grid(polyhedron.vtu "0 1 2 3 4 5 6 7" 42 "${cubeFaces}" 31)
write_grid(hexahedron.vtu "0 1 2 3 4 5 6 7" 12 "" "")
write_grid(hexahedron_of_nine.vtu "0 1 2 3 4 5 6 7 0" 12 "" "")
write_grid(lagrange_hexahedron.vtu "0 1 2 3 4 5 6 7" 72 "" "")
foreach(good polyhedron.vtu hexahedron.vtu hexahedron_of_nine.vtu lagrange_hexahedron.vtu)
  expect_render(${good} "^$")
endforeach()
foreach(bad truncated.ply huge_list.ply truncated.stl truncated_ascii.ply huge_ascii_list.ply
    point_out_of_range.ply negative_point.ply point_out_of_range.obj point_out_of_range.vtk
    grid_point_out_of_range.vtk truncated_points.vtk huge_image.vti huge_declared.vtp
    huge_declared.vtk huge_image_array.vti no_z.ply no_indices.ply no_last_line_end.ply
    missing_texture_coordinate.obj mixed_references.obj binary_point_out_of_range.ply
    cell_too_long.vtk lower_case_cell_too_long.vtk negative_texture_coordinate.obj
    items_without_properties.ply long_comment.ply offsets_out_of_order.vtk
    offsets_past_connectivity.vtk binary_cut_short.vtk hexahedron_of_three.vtu
    lagrange_tetrahedron_of_three.vtu polyhedron_face_out_of_range.vtu
    polyhedron_faces_before_stream.vtu)
  execute_process(COMMAND "${TABLESHADE}" render "${WORK_DIR}/${bad}" -o "${WORK_DIR}/bad.png"
    RESULT_VARIABLE result ERROR_VARIABLE error OUTPUT_QUIET)
  string(STRIP "${error}" error)
  if(NOT result OR EXISTS "${WORK_DIR}/bad.png" OR NOT error MATCHES "^tableshade: [^\n]*$")
    message(FATAL_ERROR "'${bad}' should fail with one line: exit ${result}, '${error}'")
  endif()
endforeach()
