#include "tauguard/codegen/emit/fixed_function.hpp"

#include "tauguard/codegen/fixed/fixed_eval.hpp"

#include <cmath>
#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

namespace tauguard::emit {

using expr::Node;
using expr::Op;

std::string FixedOpCount::text() const {
  std::ostringstream os;
  os << add << " add, " << mul << " mul, " << neg << " neg, " << rescale << " rescale, " << sincos << " sincos";
  if (abs > 0) os << ", " << abs << " abs";
  return os.str();
}

std::string fixed_signature(const FixedFunctionSpec& f, int dof) {
  const std::string n = std::to_string(dof);
  std::string s = "void " + f.name + "(const std::int32_t (&q_q28)[" + n + "]";
  if (f.takes_qd) s += ", const std::int32_t (&qd)[" + n + "]";
  if (f.takes_qdd) s += ", const std::int32_t (&qdd)[" + n + "]";
  s += ", std::int32_t (&out)[" + std::to_string(f.outputs.size()) + "], fx::Status& st)";
  return s;
}

namespace {

// The declared bound in raw units, rounded to nearest: a real input inside the range
// never raises the flag; the analysis widens the ranges by the half unit this allows.
std::int64_t raw_of(double v, int frac) { return fixed::declared_raw(v, frac); }

}  // namespace

std::string fixed_definition(const expr::Graph& g, const fixed::FixedPlan& plan, const FixedFunctionSpec& f, int dof,
                             const std::vector<fixed::Interval>& input_ranges, FixedOpCount& ops) {
  ops = {};
  const auto mark = expr::reachable(g, f.outputs);
  // Emission order is node order (operands first). Every computed value lives in a slot
  // of one int32 array; a slot is reused once its value's last reader has run, so the
  // stack the function needs is its peak number of live values, not its node count.
  // Inputs and sin/cos (leaves, computed in the function's entry before any part runs)
  // come first, so that no slot they hold is reused by a node that runs after them.
  std::vector<int> order;
  auto is_entry = [&](int id) { const Op op = g.node(id).op; return op == Op::Var || op == Op::Sin || op == Op::Cos; };
  for (int pass = 0; pass < 2; ++pass) {
    for (int id = 0; id < g.size(); ++id) {
      if (mark[static_cast<std::size_t>(id)] && g.node(id).op != Op::Const && is_entry(id) == (pass == 0)) order.push_back(id);
    }
  }
  std::vector<int> position(static_cast<std::size_t>(g.size()), -1), last_use(static_cast<std::size_t>(g.size()), -1);
  for (std::size_t k = 0; k < order.size(); ++k) position[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Node& n = g.node(order[k]);
    for (int c : {n.a, n.b}) {
      if (c >= 0) last_use[static_cast<std::size_t>(c)] = std::max(last_use[static_cast<std::size_t>(c)], static_cast<int>(k));
    }
  }
  std::vector<std::vector<std::size_t>> outputs_of(static_cast<std::size_t>(g.size()));
  for (std::size_t k = 0; k < f.outputs.size(); ++k) outputs_of[static_cast<std::size_t>(f.outputs[k].id())].push_back(k);

  std::vector<int> slot(static_cast<std::size_t>(g.size()), -1);
  std::vector<int> free_slots;
  int slots = 0;
  std::vector<std::vector<int>> release_at(order.size() + 1);

  auto F = [&](int c) { return plan.nodes[static_cast<std::size_t>(c)].frac; };
  auto ref = [&](int c) -> std::string {
    const Node& n = g.node(c);
    if (n.op == Op::Const) {
      const auto raw = plan.nodes[static_cast<std::size_t>(c)].raw_constant;
      if (raw > INT32_MAX || raw < INT32_MIN) throw std::logic_error("constant does not fit int32");
      return "std::int32_t{" + std::to_string(raw) + "}";
    }
    return "t[" + std::to_string(slot[static_cast<std::size_t>(c)]) + "]";
  };

  constexpr int kChunk = 200;  // operations per out-of-line part: bounds compile time
  std::vector<std::string> chunks;
  std::ostringstream cur;
  int in_chunk = 0;
  std::ostringstream entry;  // input clamping and sin/cos, in the function itself
  std::set<int> sincos_done;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int id = order[k];
    const Node& n = g.node(id);
    const auto& p = plan.nodes[static_cast<std::size_t>(id)];
    // Free the slots whose last reader was the previous node, then take one.
    for (int s_free : release_at[k]) free_slots.push_back(s_free);
    int s_here;
    if (!free_slots.empty()) {
      s_here = free_slots.back();
      free_slots.pop_back();
    } else {
      s_here = slots++;
    }
    slot[static_cast<std::size_t>(id)] = s_here;
    const std::string dst = "t[" + std::to_string(s_here) + "]";
    std::string rhs;
    bool in_entry = false;
    switch (n.op) {
      case Op::Const: break;
      case Op::Var: {
        if (n.var < dof) throw std::logic_error(f.name + ": a joint angle used outside sin/cos");
        const bool is_qd = n.var < 2 * dof;
        if ((is_qd && !f.takes_qd) || (!is_qd && !f.takes_qdd)) throw std::logic_error(f.name + ": input not an argument");
        const std::string src = (is_qd ? "qd[" + std::to_string(n.var - dof) : "qdd[" + std::to_string(n.var - 2 * dof)) + "]";
        const auto& r = input_ranges[static_cast<std::size_t>(n.var)];
        const int fr = plan.input_frac.at(n.var);
        rhs = "fx::clamp_input(" + src + ", " + std::to_string(raw_of(r.lo, fr)) + ", " + std::to_string(raw_of(r.hi, fr)) + ", st)";
        in_entry = true;
        break;
      }
      case Op::Sin:
      case Op::Cos: {
        const auto& r = input_ranges[static_cast<std::size_t>(n.var)];
        const std::string angle = "fx::clamp_input(q_q28[" + std::to_string(n.var) + "], " +
                                  std::to_string(raw_of(r.lo, fixed::kAngleFrac)) + ", " +
                                  std::to_string(raw_of(r.hi, fixed::kAngleFrac)) + ", st)";
        // One fx::sincos_q28 per angle, shared by its sin and cos nodes.
        if (!sincos_done.count(n.var)) {
          entry << "  const fx::SinCos sc" << n.var << " = fx::sincos_q28(" << angle << ");\n";
          sincos_done.insert(n.var);
          ++ops.sincos;
        }
        rhs = "sc" + std::to_string(n.var) + (n.op == Op::Sin ? ".sin_q30" : ".cos_q30");
        in_entry = true;
        break;
      }
      case Op::Neg:
        rhs = "fx::proven::neg<" + std::to_string(p.frac) + ", " + std::to_string(F(n.a)) + ">(" + ref(n.a) + ")";
        ++ops.neg;
        break;
      case Op::Abs:
        rhs = "fx::proven::abs<" + std::to_string(p.frac) + ", " + std::to_string(F(n.a)) + ">(" + ref(n.a) + ")";
        ++ops.abs;
        break;
      case Op::Add:
      case Op::Sub: {
        std::string a = ref(n.a), b = ref(n.b);
        int fa = F(n.a), fb = F(n.b);
        // fx::add aligns at most 30 bits apart: truncate the finer operand first.
        if (fa - fb > 30) {
          a = "fx::proven::rescale<" + std::to_string(fb + 30) + ", " + std::to_string(fa) + ">(" + a + ")";
          fa = fb + 30;
          ++ops.rescale;
        } else if (fb - fa > 30) {
          b = "fx::proven::rescale<" + std::to_string(fa + 30) + ", " + std::to_string(fb) + ">(" + b + ")";
          fb = fa + 30;
          ++ops.rescale;
        }
        if (p.frac - std::max(fa, fb) >= 32) throw std::logic_error(f.name + ": sum format too fine");
        rhs = std::string(n.op == Op::Add ? "fx::proven::add<" : "fx::proven::sub<") + std::to_string(p.frac) + ", " +
              std::to_string(fa) + ", " + std::to_string(fb) + ">(" + a + ", " + b + ")";
        ++ops.add;
        break;
      }
      case Op::Mul:
        if (F(n.a) + F(n.b) - p.frac <= -32) throw std::logic_error(f.name + ": product format too fine");
        rhs = "fx::proven::mul<" + std::to_string(p.frac) + ", " + std::to_string(F(n.a)) + ", " + std::to_string(F(n.b)) +
              ">(" + ref(n.a) + ", " + ref(n.b) + ")";
        ++ops.mul;
        break;
    }
    std::ostringstream line;
    line << "  " << dst << " = " << rhs << ";\n";
    for (std::size_t o : outputs_of[static_cast<std::size_t>(id)]) line << "  out[" << o << "] = " << dst << ";\n";
    if (in_entry) {
      entry << line.str();
    } else {
      cur << line.str();
      if (++in_chunk == kChunk) {
        chunks.push_back(cur.str());
        cur.str("");
        in_chunk = 0;
      }
    }
    // This node's slot is free after its last reader (or now, when nothing reads it).
    const int lu = last_use[static_cast<std::size_t>(id)];
    release_at[static_cast<std::size_t>(lu < 0 ? static_cast<int>(k) + 1 : lu + 1)].push_back(s_here);
  }
  if (in_chunk > 0) chunks.push_back(cur.str());

  const std::string n_out = std::to_string(f.outputs.size());
  const std::string slots_s = std::to_string(std::max(slots, 1));
  std::ostringstream os;
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    // flatten: every fx:: operation (and what it calls) is inlined into the part, so that
    // its formats are compile-time constants. Without it GCC stops inlining once a long
    // part outgrows its inline limits and calls the operations out of line (a call per
    // operation: 2 to 4x slower).
    // The parts compute with fx::proven:: operations, which truncate like the saturating
    // *_floor_dyn forms but do not clamp: the plan proves that no value after the clamped
    // inputs can leave int32 (fixed/fixed_plan.hpp), so the only flags a function raises are
    // its inputs'.
    os << "[[gnu::noinline, gnu::flatten]] static void " << f.name << "_part" << c << "(std::int32_t (&t)[" << slots_s
       << "], std::int32_t (&out)[" << n_out << "]) {\n  (void)out;\n"
       << chunks[c] << "}\n\n";
  }
  os << "// Operations: " << ops.text() << "; " << slots << " live int32 values at most.\n"
     << fixed_signature(f, dof) << " {\n  (void)q_q28;\n";
  if (f.takes_qd) os << "  (void)qd;\n";
  if (f.takes_qdd) os << "  (void)qdd;\n";
  // Not zeroed: emission is in node order, operands first, so every slot is written before
  // it is read (and GeneratedBandFixed / FixedModel tests check each function bit for bit
  // against the plan interpreter, which has no slots). Zeroing it was a memset of the whole
  // array on every call: 536 bytes for the LWR's observer terms, 270 instructions a cycle
  // on the M4.
  os << "  std::int32_t t[" << slots_s << "];\n";
  // Every input is range-checked, also those this function does not read, so that any
  // out-of-range state raises the flag whichever function sees it.
  std::set<int> read_angles, read_plain;
  for (int id : order) {
    const Node& n = g.node(id);
    if (n.op == Op::Sin || n.op == Op::Cos) read_angles.insert(n.var);
    if (n.op == Op::Var) read_plain.insert(n.var);
  }
  auto check = [&](const std::string& src, int var, int frac) {
    const auto& r = input_ranges[static_cast<std::size_t>(var)];
    os << "  (void)fx::clamp_input(" << src << ", " << raw_of(r.lo, frac) << ", " << raw_of(r.hi, frac) << ", st);\n";
  };
  for (int i = 0; i < dof; ++i) {
    if (!read_angles.count(i)) check("q_q28[" + std::to_string(i) + "]", i, fixed::kAngleFrac);
    if (f.takes_qd && !read_plain.count(dof + i)) {
      check("qd[" + std::to_string(i) + "]", dof + i, fixed::frac_for(input_ranges[static_cast<std::size_t>(dof + i)].magnitude()));  // = kQdFrac[i]
    }
    if (f.takes_qdd && !read_plain.count(2 * dof + i)) {
      check("qdd[" + std::to_string(i) + "]", 2 * dof + i,
            fixed::frac_for(input_ranges[static_cast<std::size_t>(2 * dof + i)].magnitude()));
    }
  }
  // Constant outputs (exact zeros and ones of a regressor) are stored directly.
  for (std::size_t k = 0; k < f.outputs.size(); ++k) {
    if (g.node(f.outputs[k].id()).op == Op::Const) os << "  out[" << k << "] = " << ref(f.outputs[k].id()) << ";\n";
  }
  os << entry.str();
  for (std::size_t c = 0; c < chunks.size(); ++c) os << "  " << f.name << "_part" << c << "(t, out);\n";
  os << "}\n";
  return os.str();
}

}  // namespace tauguard::emit
