// Writes the bundled genus-2 surface: test_meshes::genus_surface(2, 3).
#include "test_meshes.h"
#include <CGAL/boost/graph/IO/OFF.h>
#include <fstream>
int main(int argc, char** argv) {
  const test_meshes::Mesh m = test_meshes::genus_surface(2, 3);
  std::ofstream out(argv[1]);
  out.precision(10);
  return CGAL::IO::write_OFF(out, m) ? 0 : 1;
}
