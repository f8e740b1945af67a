// fix trajectory's text (trajectory_text.h)
#include "trajectory_text.h"

#include <algorithm>
#include <charconv>
#include <numeric>

namespace vf {

const Registry<TrajColumn> &trajectory_columns()
{
  static const Registry<TrajColumn> table(
      "trajectory column",
      {{"id", TrajField::ID, true},        {"mol", TrajField::MOL, true},
       {"type", TrajField::TYPE, true},    {"mass", TrajField::MASS, false},
       {"diameter", TrajField::DIAMETER, false}, {"radius", TrajField::RADIUS, false},
       {"x", TrajField::X, false},         {"y", TrajField::Y, false},
       {"z", TrajField::Z, false},         {"vx", TrajField::VX, false},
       {"vy", TrajField::VY, false},       {"vz", TrajField::VZ, false},
       {"fx", TrajField::FX, false},       {"fy", TrajField::FY, false},
       {"fz", TrajField::FZ, false},       {"omegax", TrajField::OMEGAX, false},
       {"omegay", TrajField::OMEGAY, false}, {"omegaz", TrajField::OMEGAZ, false},
       {"tqx", TrajField::TQX, false},     {"tqy", TrajField::TQY, false},
       {"tqz", TrajField::TQZ, false}});
  return table;
}

namespace {

// the longest text of one number: "-1.2345678901234567e-308"
constexpr size_t NUMBER_MAX = 32;

char *put_int(char *q, long long v)
{
  return std::to_chars(q, q + NUMBER_MAX, v).ptr;
}

void put_int(std::string &out, long long v)
{
  char buf[NUMBER_MAX];
  out.append(buf, put_int(buf, v));
}

// printf's %.<digits>g (to_chars with a precision is exact, as printf)
char *put_general(char *q, double v, int digits)
{
  return std::to_chars(q, q + NUMBER_MAX, v, std::chars_format::general, digits).ptr;
}

// printf's %-1.16e
void put_bound(std::string &out, double v)
{
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, 16);
  out.append(buf, r.ptr);
}

}    // namespace

void trajectory_header(std::string &out, long long step, long long natoms,
                       const std::string bounds[3], const double lo[3], const double hi[3],
                       const std::vector<const TrajColumn *> &cols)
{
  out += "ITEM: TIMESTEP\n";
  put_int(out, step);
  out += "\nITEM: NUMBER OF ATOMS\n";
  put_int(out, natoms);
  out += "\nITEM: BOX BOUNDS " + bounds[0] + " " + bounds[1] + " " + bounds[2] + "\n";
  for (int d = 0; d < 3; d++) {
    put_bound(out, lo[d]);
    out += ' ';
    put_bound(out, hi[d]);
    out += '\n';
  }
  out += "ITEM: ATOMS";
  for (const TrajColumn *c : cols) {
    out += ' ';
    out += c->name;
  }
  out += '\n';
}

void trajectory_rows(std::string &out, const double *rows, const std::vector<int> &order,
                     const std::vector<const TrajColumn *> &cols, int digits)
{
  const size_t ncol = cols.size();
  // written in place: room for the longest numbers, cut to the text's length at the end
  const size_t start = out.size();
  out.resize(start + order.size() * (ncol * (NUMBER_MAX + 1) + 1));
  char *q = &out[start];
  for (const int k : order) {
    const double *r = rows + ncol * (size_t) k;
    for (size_t c = 0; c < ncol; c++) {
      if (c) *q++ = ' ';
      q = cols[c]->integer ? put_int(q, (long long) r[c]) : put_general(q, r[c], digits);
    }
    *q++ = '\n';
  }
  out.resize((size_t) (q - out.data()));
}

std::vector<int> order_by_id(const std::vector<double> &ids)
{
  std::vector<int> order(ids.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return ids[a] < ids[b]; });
  return order;
}

std::string trajectory_bound_letters(int lo, int hi)
{
  static const char letter[] = {'p', 'f', 's', 'm'};
  auto pick = [](int code) { return code >= 0 && code < 4 ? letter[code] : '?'; };
  return std::string{pick(lo), pick(hi)};
}

void trajectory_frame(std::string &out, long long step, const std::vector<double> &id_rows,
                      const std::string bounds[3], const double lo[3], const double hi[3],
                      const std::vector<const TrajColumn *> &cols, int digits)
{
  const size_t ncol = cols.size(), width = ncol + 1, nrows = id_rows.size() / width;
  std::vector<double> ids(nrows), rows(nrows * ncol);
  for (size_t k = 0; k < nrows; k++) {
    ids[k] = id_rows[width * k];
    std::copy_n(&id_rows[width * k + 1], ncol, &rows[ncol * k]);
  }
  out.clear();
  trajectory_header(out, step, (long long) nrows, bounds, lo, hi, cols);
  trajectory_rows(out, rows.data(), order_by_id(ids), cols, digits);
}

}    // namespace vf
