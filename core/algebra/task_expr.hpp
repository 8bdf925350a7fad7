#pragma once
// The composition language (thesis chapters 3 and 5): one syntax tree over base-task names.
//   or:  |  ||  or  ∨      and: &  &&  and  ∧      not: !  ~  not  ¬      xor: ^  xor  ⊻
//   constants: 1 true top ⊤ (the upper bound M_SUP), 0 false bottom ⊥ (the lower bound M_INF)
// Precedence ! > & > ^ > |; binary operators associate to the left.
// Limits: kMaxExprLength characters and kMaxExprNesting levels of parentheses and negations. A
// chain a | b | c ... is a left-deep tree of any length; every walk over a tree (evaluation,
// printing, comparison, release) loops along left spines, so only nesting costs stack.
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ta {

enum class Op { Top, Bottom, Base, Not, And, Or, Xor };

inline constexpr std::size_t kMaxExprLength = 65'536;  // characters of a typed expression
inline constexpr int kMaxExprNesting = 256;            // parentheses and negations, one inside another

struct TaskExpr {
  Op op = Op::Bottom;
  int base = -1;  // index into the names, for Op::Base
  std::shared_ptr<const TaskExpr> lhs, rhs;  // rhs only for binary operators

  static TaskExpr top();
  static TaskExpr bottom();
  static TaskExpr var(int base);
  static TaskExpr negate(TaskExpr e);
  static TaskExpr binary(Op op, TaskExpr a, TaskExpr b);
  // Releases long chains without recursing once per node.
  ~TaskExpr();
  TaskExpr() = default;
  TaskExpr(Op o, int b, std::shared_ptr<const TaskExpr> l, std::shared_ptr<const TaskExpr> r) : op(o), base(b), lhs(std::move(l)), rhs(std::move(r)) {}
  TaskExpr(const TaskExpr&) = default;
  TaskExpr(TaskExpr&&) noexcept = default;
  TaskExpr& operator=(const TaskExpr&) = default;
  TaskExpr& operator=(TaskExpr&&) noexcept = default;

  // Number of base-task occurrences (the size a minimal expression minimises).
  int leaves() const;
  int operators() const;
  bool operator==(const TaskExpr& o) const;
  // Whether any node satisfies `pred` (an explicit stack: no recursion).
  bool any_node(const std::function<bool(const TaskExpr&)>& pred) const;
};

inline bool is_binary(Op op) { return op == Op::And || op == Op::Or || op == Op::Xor; }

// A parse error: column is 1-based, counted in characters (so ∨ is one column).
class ExprError : public std::runtime_error {
 public:
  ExprError(int column, const std::string& what) : std::runtime_error(what), column_(column) {}
  int column() const { return column_; }

 private:
  int column_;
};

// Parses over known task names; an unknown name is an error listing them.
TaskExpr parse_expr(const std::string& text, const std::vector<std::string>& names);
// Parses accepting any name: names met for the first time are appended to `names`.
TaskExpr parse_expr_open(const std::string& text, std::vector<std::string>& names);

// Compact: ASCII without spaces, what Ascii falls back to when its spaced form would be longer than
// kMaxExprLength (so a parsed expression always prints as text that parses).
enum class Notation { Ascii, Unicode, Compact };
// Canonical printing with the fewest parentheses; parse_expr(print_expr(e)) == e.
std::string print_expr(const TaskExpr& e, const std::vector<std::string>& names, Notation n = Notation::Ascii);

}  // namespace ta
