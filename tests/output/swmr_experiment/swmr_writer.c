// The writer of the SWMR experiment (kill_swmr_writer.sh, docs/output.md "Why not SWMR"): appends rows of N x 2
// doubles to /frames/position and one double to /frames/time, flushing after every row, and prints each row index
// once its flush returned (the "reported" row).
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#define N 200
int main(int argc, char** argv) {
  const char* path = argv[1];
  int swmr = atoi(argv[2]);
  long rows = argc > 3 ? atol(argv[3]) : 1000000;
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  hsize_t d0[3] = {0, N, 2}, mx[3] = {H5S_UNLIMITED, N, 2}, ch[3] = {16, N, 2};
  hid_t sp = H5Screate_simple(3, d0, mx);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE); H5Pset_chunk(dcpl, 3, ch);
  hid_t g = H5Gcreate2(f, "/frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hid_t pos = H5Dcreate2(g, "position", H5T_IEEE_F64LE, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  hsize_t t0[1] = {0}, tm[1] = {H5S_UNLIMITED}, tc[1] = {512};
  hid_t sp1 = H5Screate_simple(1, t0, tm);
  hid_t dcpl1 = H5Pcreate(H5P_DATASET_CREATE); H5Pset_chunk(dcpl1, 1, tc);
  hid_t tim = H5Dcreate2(g, "time", H5T_IEEE_F64LE, sp1, H5P_DEFAULT, dcpl1, H5P_DEFAULT);
  if (swmr && H5Fstart_swmr_write(f) < 0) { fprintf(stderr, "start_swmr_write failed\n"); return 1; }
  static double buf[N][2];
  struct timespec a, b; clock_gettime(CLOCK_MONOTONIC, &a);
  for (long r = 0; r < rows; ++r) {
    for (int i = 0; i < N; ++i) { buf[i][0] = r + i * 1e-3; buf[i][1] = -r; }
    hsize_t nd[3] = {r + 1, N, 2}; H5Dset_extent(pos, nd);
    hid_t fs = H5Dget_space(pos); hsize_t st[3] = {r, 0, 0}, cn[3] = {1, N, 2};
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, st, NULL, cn, NULL);
    hid_t ms = H5Screate_simple(3, cn, NULL);
    H5Dwrite(pos, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, buf); H5Sclose(ms); H5Sclose(fs);
    hsize_t nt[1] = {r + 1}; H5Dset_extent(tim, nt);
    fs = H5Dget_space(tim); hsize_t s1[1] = {r}, c1[1] = {1};
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, s1, NULL, c1, NULL);
    ms = H5Screate_simple(1, c1, NULL); double tv = r;
    H5Dwrite(tim, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, &tv); H5Sclose(ms); H5Sclose(fs);
    if (swmr) { H5Dflush(pos); H5Dflush(tim); } else H5Fflush(f, H5F_SCOPE_GLOBAL);
    printf("%ld\n", r); fflush(stdout);
  }
  clock_gettime(CLOCK_MONOTONIC, &b);
  fprintf(stderr, "%ld rows in %.3f s: %.1f us per row\n", rows, (b.tv_sec - a.tv_sec) + 1e-9 * (b.tv_nsec - a.tv_nsec),
          1e6 * ((b.tv_sec - a.tv_sec) + 1e-9 * (b.tv_nsec - a.tv_nsec)) / rows);
  H5Dclose(pos); H5Dclose(tim); H5Gclose(g); H5Fclose(f);
  return 0;
}
