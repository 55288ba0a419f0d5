// Expression graph shared by every tauguard emitter.
//
// A hash-consed DAG of scalar operations over named inputs. Structurally equal
// subexpressions are one node, so common subexpressions are shared by construction, and
// every constructor folds constants and the identities x*0, x*1, x*(-1), x+0, --x (and for
// |x|: |c|, ||x||, |-x|, |c x| = |c| |x|, |x x| = x x). This is
// the single source the double emitter and (later) the fixed-point range analysis read.
//
// Node ids are topologically ordered: a node's operands always have smaller ids.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace tauguard::expr {

enum class Op : std::uint8_t {
  Const,  // value
  Var,    // input variable number `var`
  Sin,    // sin(input `var`)
  Cos,    // cos(input `var`)
  Add,    // a + b
  Sub,    // a - b
  Mul,    // a * b
  Neg,    // -a
  Abs,    // |a| (model-based thresholds, eq. 3.36); never differentiated
};

struct Node {
  Op op;
  int a = -1;
  int b = -1;
  int var = -1;
  double value = 0.0;
};

class Graph;

// A handle: a node id in a graph. Cheap to copy; arithmetic builds new nodes.
class Ex {
 public:
  Ex() = default;
  Ex(Graph* g, int id) : g_(g), id_(id) {}
  int id() const { return id_; }
  Graph* graph() const { return g_; }
  bool valid() const { return g_ != nullptr; }
  bool is_const() const;
  bool is_zero() const;
  bool is_one() const;
  double const_value() const;  // only when is_const()

 private:
  Graph* g_ = nullptr;
  int id_ = -1;
};

class Graph {
 public:
  Graph();
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;

  Ex constant(double v);
  Ex zero() { return constant(0.0); }
  Ex one() { return constant(1.0); }
  // Input variable `index`, with a name used by the emitters (e.g. "q[2]").
  Ex var(int index);
  Ex sin_of(int var_index);
  Ex cos_of(int var_index);

  Ex add(Ex a, Ex b);
  Ex sub(Ex a, Ex b);
  Ex mul(Ex a, Ex b);
  Ex neg(Ex a);
  Ex abs(Ex a);

  const Node& node(int id) const { return nodes_[static_cast<std::size_t>(id)]; }
  int size() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Key {
    Op op;
    int a, b, var;
    std::uint64_t bits;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  Ex intern(const Node& n);
  // e as c * x: returns x's id and sets c (c = 1 when e is not a constant multiple).
  int scaled_term(Ex e, double& c) const;

  std::vector<Node> nodes_;
  std::unordered_map<Key, int, KeyHash> index_;
};

Ex operator+(Ex a, Ex b);
Ex operator-(Ex a, Ex b);
Ex operator*(Ex a, Ex b);
Ex operator-(Ex a);
Ex abs(Ex a);
Ex operator*(double c, Ex b);
Ex& operator+=(Ex& a, Ex b);
Ex& operator-=(Ex& a, Ex b);

// Marks the nodes reachable from `roots`.
std::vector<char> reachable(const Graph& g, const std::vector<Ex>& roots);

}  // namespace tauguard::expr
