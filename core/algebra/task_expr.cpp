#include "algebra/task_expr.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "algebra/expr_lexer.hpp"

namespace ta {

TaskExpr TaskExpr::top() { return TaskExpr{Op::Top, -1, nullptr, nullptr}; }
TaskExpr TaskExpr::bottom() { return TaskExpr{Op::Bottom, -1, nullptr, nullptr}; }
TaskExpr TaskExpr::var(int base) { return TaskExpr{Op::Base, base, nullptr, nullptr}; }
// the nodes are built mutable, so the releasing destructor may take their children
TaskExpr TaskExpr::negate(TaskExpr e) { return TaskExpr{Op::Not, -1, std::make_shared<TaskExpr>(std::move(e)), nullptr}; }
TaskExpr TaskExpr::binary(Op op, TaskExpr a, TaskExpr b) {
  return TaskExpr{op, -1, std::make_shared<TaskExpr>(std::move(a)), std::make_shared<TaskExpr>(std::move(b))};
}

TaskExpr::~TaskExpr() {
  if (!lhs && !rhs) return;
  // children this node alone owns and that have children of their own are emptied before they
  // die, so no destructor recurses; leaves and shared children are released as usual (the list
  // is allocated only for trees deeper than one level)
  std::vector<std::shared_ptr<const TaskExpr>> pending;
  auto take = [&pending](std::shared_ptr<const TaskExpr>& c) {
    if (c && c.use_count() == 1 && (c->lhs || c->rhs)) pending.push_back(std::move(c));
  };
  take(lhs);
  take(rhs);
  while (!pending.empty()) {
    std::shared_ptr<const TaskExpr> n = std::move(pending.back());
    pending.pop_back();
    auto& owned = const_cast<TaskExpr&>(*n);  // made by make_shared<TaskExpr>: not a const object; n is its only owner
    take(owned.lhs);
    take(owned.rhs);
  }
}

bool TaskExpr::any_node(const std::function<bool(const TaskExpr&)>& pred) const {
  std::vector<const TaskExpr*> todo{this};
  while (!todo.empty()) {
    const TaskExpr* n = todo.back();
    todo.pop_back();
    if (pred(*n)) return true;
    if (n->lhs) todo.push_back(n->lhs.get());
    if (n->rhs) todo.push_back(n->rhs.get());
  }
  return false;
}

int TaskExpr::leaves() const {
  int n = 0;
  any_node([&n](const TaskExpr& e) {
    n += e.op == Op::Base;
    return false;
  });
  return n;
}

int TaskExpr::operators() const {
  int n = 0;
  any_node([&n](const TaskExpr& e) {
    n += e.lhs != nullptr;
    return false;
  });
  return n;
}

bool TaskExpr::operator==(const TaskExpr& o) const {
  std::vector<std::pair<const TaskExpr*, const TaskExpr*>> todo{{this, &o}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    if (a->op != b->op || a->base != b->base || !!a->lhs != !!b->lhs || !!a->rhs != !!b->rhs) return false;
    if (a->lhs) todo.emplace_back(a->lhs.get(), b->lhs.get());
    if (a->rhs) todo.emplace_back(a->rhs.get(), b->rhs.get());
  }
  return true;
}

namespace {

class Parser {
 public:
  Parser(const std::string& text, std::vector<std::string>& names, bool open)
      : toks_(tokenize(text)), names_(names), open_(open) {}

  TaskExpr parse() {
    if (toks_[0].kind == Tok::End) throw ExprError(1, "empty expression: expected a task name, a constant or '(' at column 1");
    TaskExpr e = parse_or();
    if (peek().kind != Tok::End) {
      const Token& t = peek();
      if (t.kind == Tok::RParen)
        throw ExprError(t.column, "unmatched ')' at column " + std::to_string(t.column));
      throw ExprError(t.column, "expected an operator (| & ^) or the end of the expression at column " + std::to_string(t.column) + ", found " + shown(t));
    }
    return e;
  }

 private:
  const Token& peek() const { return toks_[pos_]; }
  const Token& take() { return toks_[pos_++]; }
  static std::string shown(const Token& t) { return t.kind == Tok::End ? "the end" : "'" + t.text + "'"; }

  TaskExpr parse_or() {
    TaskExpr e = parse_xor();
    while (peek().kind == Tok::Or) { take(); e = TaskExpr::binary(Op::Or, std::move(e), parse_xor()); }
    return e;
  }
  TaskExpr parse_xor() {
    TaskExpr e = parse_and();
    while (peek().kind == Tok::Xor) { take(); e = TaskExpr::binary(Op::Xor, std::move(e), parse_and()); }
    return e;
  }
  TaskExpr parse_and() {
    TaskExpr e = parse_unary();
    while (peek().kind == Tok::And) { take(); e = TaskExpr::binary(Op::And, std::move(e), parse_unary()); }
    return e;
  }
  // Parentheses and negations recurse; kMaxExprNesting bounds the stack they take.
  struct Nest {
    Parser& p;
    explicit Nest(Parser& parser, const Token& at) : p(parser) {
      if (++p.depth_ > kMaxExprNesting)
        throw ExprError(at.column, "expression nested too deeply at column " + std::to_string(at.column) + ": at most " + std::to_string(kMaxExprNesting) +
                                       " parentheses and negations one inside another");
    }
    ~Nest() { --p.depth_; }
  };
  TaskExpr parse_unary() {
    if (peek().kind == Tok::Not) {
      const Nest nest(*this, take());
      return TaskExpr::negate(parse_unary());
    }
    return parse_primary();
  }
  TaskExpr parse_primary() {
    const Token& t = take();
    switch (t.kind) {
      case Tok::Top: return TaskExpr::top();
      case Tok::Bottom: return TaskExpr::bottom();
      case Tok::Name: return TaskExpr::var(lookup(t));
      case Tok::LParen: {
        const Nest nest(*this, t);
        TaskExpr e = parse_or();
        if (peek().kind != Tok::RParen)
          throw ExprError(peek().column, "expected ')' at column " + std::to_string(peek().column) + " to close the '(' at column " +
                                             std::to_string(t.column) + ", found " + shown(peek()));
        take();
        return e;
      }
      default:
        throw ExprError(t.column, "expected a task name, a constant or '(' at column " + std::to_string(t.column) + ", found " +
                                      (t.kind == Tok::End ? std::string("the end of the expression") : "'" + t.text + "'"));
    }
  }
  int lookup(const Token& t) {
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == t.text) return static_cast<int>(i);
    if (open_) {
      names_.push_back(t.text);
      return static_cast<int>(names_.size() - 1);
    }
    std::string known;
    for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
    throw ExprError(t.column, "unknown task '" + t.text + "' at column " + std::to_string(t.column) + "; known tasks: " + (known.empty() ? "none" : known));
  }

  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::vector<std::string>& names_;
  bool open_;
};

int precedence(Op op) {
  switch (op) {
    case Op::Or: return 1;
    case Op::Xor: return 2;
    case Op::And: return 3;
    case Op::Not: return 4;
    default: return 5;
  }
}

void print(const TaskExpr& e, const std::vector<std::string>& names, Notation n, std::ostringstream& out);

// A left operand of lower precedence needs parentheses; a right one of equal precedence too (left
// association).
void print_child(const TaskExpr& c, bool paren, const std::vector<std::string>& names, Notation n, std::ostringstream& out) {
  if (paren) out << "(";
  print(c, names, n, out);
  if (paren) out << ")";
}

void print(const TaskExpr& e, const std::vector<std::string>& names, Notation n, std::ostringstream& out) {
  const bool u = n == Notation::Unicode;
  // the left spine of a chain, down to its first operand that is not printed bare
  std::vector<const TaskExpr*> spine;
  const TaskExpr* first = &e;
  while (is_binary(first->op) && precedence(first->lhs->op) >= precedence(first->op)) {
    spine.push_back(first);
    first = first->lhs.get();
  }
  switch (first->op) {
    case Op::Top: out << (u ? "⊤" : "1"); break;
    case Op::Bottom: out << (u ? "⊥" : "0"); break;
    case Op::Base:
      out << (first->base >= 0 && static_cast<std::size_t>(first->base) < names.size() ? names[static_cast<std::size_t>(first->base)] : "?");
      break;
    case Op::Not:
      out << (u ? "¬" : "!");
      print_child(*first->lhs, precedence(first->lhs->op) < precedence(Op::Not), names, n, out);
      break;
    default:  // a binary node whose left operand needs parentheses
      print_child(*first->lhs, true, names, n, out);
      spine.push_back(first);
  }
  for (auto it = spine.rbegin(); it != spine.rend(); ++it) {
    const TaskExpr& b = **it;
    const std::string op = b.op == Op::Or ? (u ? "∨" : "|") : b.op == Op::And ? (u ? "∧" : "&") : (u ? "⊻" : "^");
    out << (n == Notation::Compact ? op : " " + op + " ");
    print_child(*b.rhs, precedence(b.rhs->op) <= precedence(b.op), names, n, out);
  }
}

}  // namespace

TaskExpr parse_expr(const std::string& text, const std::vector<std::string>& names) {
  std::vector<std::string> copy = names;
  return Parser(text, copy, false).parse();
}

TaskExpr parse_expr_open(const std::string& text, std::vector<std::string>& names) {
  return Parser(text, names, true).parse();
}

std::string print_expr(const TaskExpr& e, const std::vector<std::string>& names, Notation n) {
  std::ostringstream out;
  print(e, names, n, out);
  // spaces can double a long chain's length; without them the text is no longer than any that
  // parses to `e` (its parentheses are the fewest), so it parses back
  if (n == Notation::Ascii && out.str().size() > kMaxExprLength) return print_expr(e, names, Notation::Compact);
  return out.str();
}

}  // namespace ta
