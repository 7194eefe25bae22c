// Test helper: opens an HDF5 file read-only (as a viewer would), creates "<file>.held", keeps
// the file open for the given seconds, then closes it and removes the marker.
#include <hdf5.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  const hid_t f = H5Fopen(argv[1], H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return 1;
  const std::string marker = std::string(argv[1]) + ".held";
  std::fclose(std::fopen(marker.c_str(), "w"));
  sleep(unsigned(std::atoi(argv[2])));
  H5Fclose(f);
  std::remove(marker.c_str());
  return 0;
}
