// make-hex-mesh: writes a box of NX x NY x NZ hexahedra (HEX8) as an Exodus II mesh, element ids
// x fastest (the order of Peridigm's PdQuickGrid), one block (id 1), and node set 1 on x = x0.
// Used to make the Exodus member of the discretization-equivalence case.
//   make-hex-mesh OUT.g X0 Y0 Z0 LX LY LZ NX NY NZ
#include <exodusII.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 11) {
    std::fprintf(stderr, "usage: make-hex-mesh OUT.g X0 Y0 Z0 LX LY LZ NX NY NZ\n");
    return 2;
  }
  const double o[3] = {std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4])};
  const double l[3] = {std::atof(argv[5]), std::atof(argv[6]), std::atof(argv[7])};
  const int n[3] = {std::atoi(argv[8]), std::atoi(argv[9]), std::atoi(argv[10])};
  const int nn[3] = {n[0] + 1, n[1] + 1, n[2] + 1};
  auto node = [&](int i, int j, int k) { return 1 + i + nn[0] * (j + nn[1] * k); };
  std::vector<double> x, y, z;
  for (int k = 0; k < nn[2]; ++k)
    for (int j = 0; j < nn[1]; ++j)
      for (int i = 0; i < nn[0]; ++i) {
        x.push_back(o[0] + l[0] * i / n[0]);
        y.push_back(o[1] + l[1] * j / n[1]);
        z.push_back(o[2] + l[2] * k / n[2]);
      }
  std::vector<int> conn, face;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (int c : {node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k), node(i, j, k + 1),
                      node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)})
          conn.push_back(c);
  for (int k = 0; k < nn[2]; ++k)
    for (int j = 0; j < nn[1]; ++j) face.push_back(node(0, j, k));
  int cpu = 8, io = 8;
  const int exo = ex_create(argv[1], EX_CLOBBER, &cpu, &io);
  if (exo < 0) return 1;
  const int num_nodes = static_cast<int>(x.size()), num_elem = n[0] * n[1] * n[2];
  int bad = ex_put_init(exo, "hex box", 3, num_nodes, num_elem, 1, 1, 0) < 0;
  bad |= ex_put_coord(exo, x.data(), y.data(), z.data()) < 0;
  bad |= ex_put_block(exo, EX_ELEM_BLOCK, 1, "HEX8", num_elem, 8, 0, 0, 0) < 0;
  bad |= ex_put_conn(exo, EX_ELEM_BLOCK, 1, conn.data(), nullptr, nullptr) < 0;
  bad |= ex_put_set_param(exo, EX_NODE_SET, 1, static_cast<int>(face.size()), 0) < 0;
  bad |= ex_put_set(exo, EX_NODE_SET, 1, face.data(), nullptr) < 0;
  ex_close(exo);
  return bad ? 1 : 0;
}
