// Core unit tests of fix trajectory's text (src_fix/core/trajectory_text.*): numbers as printf's
// %.<D>g (every digit count, negative zero, tiny, huge, integral values, next to rounding
// midpoints) and %-1.16e, the header and the rows in ID order, a whole frame from gathered rows,
// the boundary letters, the column registry's names and message.
#include "check.h"
#include "trajectory_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace vf;

namespace {

std::string printf_g(double v, int digits)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

void test_numbers()
{
  const TrajColumn *x = trajectory_columns().find("x");
  std::vector<const TrajColumn *> cols = {x};
  std::mt19937_64 gen(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> vals = {0.0, -0.0, 1.0, -6.5, 2e-5, 1e-300, 5e-324, 1.7976931348623157e308,
                              123456789.0, 0.1, 1.0 / 3.0, 9.9999999995e-5, 999999.5};
  for (int k = 0; k < 20000; k++) vals.push_back(normal(gen) * std::pow(10.0, k % 40 - 20));
  int bad = 0;
  for (int digits = 1; digits <= 17; digits++)
    for (double v : vals) {
      std::string out;
      trajectory_rows(out, &v, {0}, cols, digits);
      if (out != printf_g(v, digits) + "\n" && bad++ < 5)
        std::printf("%.17g with %d digits: %s, printf %s\n", v, digits, out.c_str(),
                    printf_g(v, digits).c_str());
    }
  CHECK(bad == 0);
}

// the values next to a rounding midpoint of D digits (the midpoint's nearest double and its two
// neighbours, which round down, up or tie), values that round up to the next power of ten, and
// random bits at every exponent
void test_midpoints()
{
  const TrajColumn *x = trajectory_columns().find("x");
  std::vector<const TrajColumn *> cols = {x};
  std::mt19937_64 gen(11);
  std::uniform_int_distribution<long long> mant(0, 999999999999999LL);
  std::uniform_int_distribution<int> expo(-320, 308);
  int bad = 0, checked = 0;
  auto check = [&](double v, int digits) {
    std::string out;
    trajectory_rows(out, &v, {0}, cols, digits);
    checked++;
    if (out != printf_g(v, digits) + "\n" && bad++ < 5)
      std::printf("%.17g with %d digits: %s, printf %s\n", v, digits, out.c_str(),
                  printf_g(v, digits).c_str());
  };
  for (int digits = 1; digits <= 16; digits++)
    for (int k = 0; k < 4000; k++) {
      // a midpoint: D random digits, then a 5, at a random exponent
      char text[64];
      const long long m = mant(gen) % (long long) std::pow(10.0, digits);
      std::snprintf(text, sizeof text, "%s%0*lld5e%d", k % 2 ? "-" : "", digits, m, expo(gen));
      const double v = std::strtod(text, nullptr);
      for (double w : {v, std::nextafter(v, -INFINITY), std::nextafter(v, INFINITY)}) check(w, digits);
      // 9...9 followed by a digit: rounds up to a power of ten (or stays)
      std::snprintf(text, sizeof text, "%.*s%de%d", digits, "99999999999999999", k % 10,
                    expo(gen) % 300);
      check(std::strtod(text, nullptr), digits);
      // random bits
      uint64_t bits = gen();
      double r;
      std::memcpy(&r, &bits, sizeof r);
      if (std::isfinite(r)) check(r, digits);
    }
  CHECK(checked > 200000);
  CHECK(bad == 0);
}

void test_frame()
{
  const auto &reg = trajectory_columns();
  std::vector<const TrajColumn *> cols = {reg.find("id"), reg.find("type"), reg.find("x"),
                                          reg.find("fz")};
  const std::string bounds[3] = {"pp", "ff", "mm"};
  const double lo[3] = {-5.5617011516552392e-03, 0.0, -1.0}, hi[3] = {1.0, 2.5e-7, 1e10};
  std::string out;
  trajectory_header(out, 670, 2, bounds, lo, hi, cols);
  CHECK(out == "ITEM: TIMESTEP\n670\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp ff mm\n"
               "-5.5617011516552392e-03 1.0000000000000000e+00\n"
               "0.0000000000000000e+00 2.4999999999999999e-07\n"
               "-1.0000000000000000e+00 1.0000000000000000e+10\n"
               "ITEM: ATOMS id type x fz\n");
  // rows of IDs 7 and 3, written in ID order
  const double rows[8] = {7, 2, 0.25, -0.0, 3, 1, -1e-5, 12.5};
  const std::vector<int> order = order_by_id({7.0, 3.0});
  CHECK(order.size() == 2 && order[0] == 1 && order[1] == 0);
  std::string lines;
  trajectory_rows(lines, rows, order, cols, 9);
  CHECK(lines == "3 1 -1e-05 12.5\n7 2 0.25 -0\n");
  // the whole frame from gathered rows (ID first), as the engines' fixes hand them over
  const std::vector<double> id_rows = {7, 7, 2, 0.25, -0.0, 3, 3, 1, -1e-5, 12.5};
  std::string frame;
  trajectory_frame(frame, 670, id_rows, bounds, lo, hi, cols, 9);
  CHECK(frame == out + lines);
  CHECK(trajectory_bound_letters(0, 0) == "pp" && trajectory_bound_letters(1, 3) == "fm" &&
        trajectory_bound_letters(2, 2) == "ss" && trajectory_bound_letters(4, -1) == "??");
}

void test_registry()
{
  const auto &reg = trajectory_columns();
  CHECK(reg.entries().size() == 21);
  CHECK(reg.find("omegaz") && reg.find("omegaz")->field == TrajField::OMEGAZ);
  CHECK(reg.find("mol")->integer && !reg.find("mass")->integer);
  CHECK(!reg.find("q"));
  CHECK(reg.unknown("q").find("unknown trajectory column 'q'") == 0);
}

}    // namespace

int main()
{
  test_numbers();
  test_midpoints();
  test_frame();
  test_registry();
  return vf_test::finish("test_trajectory_text");
}
