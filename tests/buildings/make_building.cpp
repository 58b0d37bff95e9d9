// Writes a generated floor plan (tests/buildings/buildings.hpp) to stdout, for measuring the
// CLI on large inputs:
//   make_building grid 200 > b200.json     (20 × 10 rooms of 3 × 3 m, 370 doors)
//   make_building far 1000 > far.json      (a 1 m room at (1000, 1000) beside a normal one)
//   make_building vertices 20000 > v.json  (one room of 20 000 vertices)
#include <cstdlib>
#include <iostream>
#include <string>

#include "buildings.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: make_building grid ROOMS | far METRES | vertices COUNT\n";
    return 2;
  }
  const std::string kind = argv[1];
  const double n = std::atof(argv[2]);
  if (kind == "grid" && n >= 1)
    std::cout << sappo::buildings::grid_building(static_cast<int>(n)).dump() << "\n";
  else if (kind == "far" && n > 10)
    std::cout << sappo::buildings::far_apart(n).dump() << "\n";
  else if (kind == "vertices" && n >= 4)
    std::cout << sappo::buildings::many_vertices(static_cast<int>(n)).dump() << "\n";
  else {
    std::cerr << "make_building: unknown kind or count out of range\n";
    return 2;
  }
  return 0;
}
