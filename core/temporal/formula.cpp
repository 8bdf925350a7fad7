#include "temporal/formula.hpp"

#include <algorithm>
#include <sstream>

#include "algebra/expr_lexer.hpp"

namespace ta {

Formula Formula::of(TaskExpr e) {
  Formula f;
  f.atom = std::move(e);
  return f;
}

Formula Formula::unary(TemporalOp op, Formula a) {
  // Boolean negation of a Boolean expression stays one atom
  if (op == TemporalOp::Not && a.op == TemporalOp::Atom) return of(TaskExpr::negate(std::move(a.atom)));
  Formula f;
  f.op = op;
  f.lhs = std::make_shared<const Formula>(std::move(a));
  return f;
}

Formula Formula::binary(TemporalOp op, Formula a, Formula b) {
  if ((op == TemporalOp::And || op == TemporalOp::Or) && a.op == TemporalOp::Atom && b.op == TemporalOp::Atom)
    return of(TaskExpr::binary(op == TemporalOp::And ? Op::And : Op::Or, std::move(a.atom), std::move(b.atom)));
  Formula f;
  f.op = op;
  f.lhs = std::make_shared<const Formula>(std::move(a));
  f.rhs = std::make_shared<const Formula>(std::move(b));
  return f;
}

namespace {

enum class Word { None, Next, Eventually, Always, Until, Then, Never };

// Operators between formulas (not inside a Boolean atom) bound the tree every later walk recurses
// over; an atom's chains are walked without recursion.
constexpr int kMaxFormulaOperators = 1024;

class FormulaParser {
 public:
  FormulaParser(const std::string& text, const std::vector<std::string>& names) : toks_(tokenize(text)), names_(names) {}

  Formula parse() {
    if (toks_[0].kind == Tok::End) throw ExprError(1, "empty formula: expected a task name, a temporal operator or '(' at column 1");
    Formula f = parse_then();
    if (peek().kind != Tok::End) {
      const Token& t = peek();
      if (t.kind == Tok::RParen) throw ExprError(t.column, "unmatched ')' at column " + std::to_string(t.column));
      throw ExprError(t.column, "expected an operator (| & ^ until then) or the end of the formula at column " + std::to_string(t.column) + ", found " + shown(t));
    }
    return f;
  }

 private:
  const Token& peek() const { return toks_[pos_]; }
  const Token& take() { return toks_[pos_++]; }
  static std::string shown(const Token& t) { return t.kind == Tok::End ? "the end" : "'" + t.text + "'"; }

  // A name token read as an operator: the words always, the letters unless a task has that name.
  Word word(const Token& t) const {
    if (t.kind != Tok::Name) return Word::None;
    const std::string& w = t.text;
    if (w == "next") return Word::Next;
    if (w == "eventually") return Word::Eventually;
    if (w == "always") return Word::Always;
    if (w == "until") return Word::Until;
    if (w == "then") return Word::Then;
    if (w == "never") return Word::Never;
    if (w.size() != 1 || std::find(names_.begin(), names_.end(), w) != names_.end()) return Word::None;
    switch (w[0]) {
      case 'X': return Word::Next;
      case 'F': return Word::Eventually;
      case 'G': return Word::Always;
      case 'U': return Word::Until;
      default: return Word::None;
    }
  }

  // A then B = F(A & X F B), chains to the right: A then (B then C)
  Formula parse_then() {
    Formula a = parse_or();
    if (word(peek()) != Word::Then) return a;
    const Nest nest(*this, take());
    Formula b = parse_then();
    return counted(Formula::unary(TemporalOp::Eventually, Formula::binary(TemporalOp::And, std::move(a), Formula::unary(TemporalOp::Next, Formula::unary(TemporalOp::Eventually, std::move(b))))),
                   nest.column);
  }
  Formula parse_or() {
    Formula f = parse_xor();
    while (peek().kind == Tok::Or) {
      const int column = take().column;
      f = counted(Formula::binary(TemporalOp::Or, std::move(f), parse_xor()), column);
    }
    return f;
  }
  Formula parse_xor() {
    Formula f = parse_and();
    while (peek().kind == Tok::Xor) {
      const int column = take().column;
      Formula g = parse_and();
      // a ^ b: one atom for two Boolean operands, else (a & !b) | (!a & b)
      if (f.op == TemporalOp::Atom && g.op == TemporalOp::Atom) {
        f = Formula::of(TaskExpr::binary(Op::Xor, std::move(f.atom), std::move(g.atom)));
      } else {
        Formula left = Formula::binary(TemporalOp::And, f, Formula::unary(TemporalOp::Not, g));
        f = counted(Formula::binary(TemporalOp::Or, std::move(left), Formula::binary(TemporalOp::And, Formula::unary(TemporalOp::Not, f), g)), column);
      }
    }
    return f;
  }
  Formula parse_and() {
    Formula f = parse_until();
    while (peek().kind == Tok::And) {
      const int column = take().column;
      f = counted(Formula::binary(TemporalOp::And, std::move(f), parse_until()), column);
    }
    return f;
  }
  Formula parse_until() {
    Formula a = parse_unary();
    if (word(peek()) != Word::Until) return a;
    const Nest nest(*this, take());
    return counted(Formula::binary(TemporalOp::Until, std::move(a), parse_until()), nest.column);
  }
  // Parentheses, prefix operators and right-grouped chains recurse; kMaxExprNesting bounds them.
  struct Nest {
    FormulaParser& p;
    int column;
    Nest(FormulaParser& parser, const Token& at) : p(parser), column(at.column) {
      if (++p.depth_ > kMaxExprNesting)
        throw ExprError(at.column, "formula nested too deeply at column " + std::to_string(at.column) + ": at most " + std::to_string(kMaxExprNesting) +
                                       " parentheses, prefix operators, untils and thens one inside another");
    }
    ~Nest() { --p.depth_; }
  };
  Formula parse_unary() {
    const Token& t = peek();
    const Word w = word(t);
    if (t.kind == Tok::Not || w == Word::Next || w == Word::Eventually || w == Word::Always || w == Word::Never) {
      const Nest nest(*this, take());
      Formula a = parse_unary();
      switch (w) {
        case Word::Next: return counted(Formula::unary(TemporalOp::Next, std::move(a)), nest.column);
        case Word::Eventually: return counted(Formula::unary(TemporalOp::Eventually, std::move(a)), nest.column);
        case Word::Always: return counted(Formula::unary(TemporalOp::Always, std::move(a)), nest.column);
        case Word::Never: return counted(Formula::unary(TemporalOp::Always, Formula::unary(TemporalOp::Not, std::move(a))), nest.column);
        default: return counted(Formula::unary(TemporalOp::Not, std::move(a)), nest.column);
      }
    }
    return parse_primary();
  }
  Formula parse_primary() {
    const Token& t = take();
    if (word(t) == Word::Until || word(t) == Word::Then)
      throw ExprError(t.column, "'" + t.text + "' at column " + std::to_string(t.column) + " needs a formula before it");
    switch (t.kind) {
      case Tok::Top: return Formula::of(TaskExpr::top());
      case Tok::Bottom: return Formula::of(TaskExpr::bottom());
      case Tok::Name: return Formula::of(TaskExpr::var(lookup(t)));
      case Tok::LParen: {
        const Nest nest(*this, t);
        Formula f = parse_then();
        if (peek().kind != Tok::RParen)
          throw ExprError(peek().column, "expected ')' at column " + std::to_string(peek().column) + " to close the '(' at column " + std::to_string(t.column) +
                                             ", found " + shown(peek()));
        take();
        return f;
      }
      default:
        throw ExprError(t.column, "expected a task name, a constant, a temporal operator or '(' at column " + std::to_string(t.column) + ", found " +
                                      (t.kind == Tok::End ? std::string("the end of the formula") : "'" + t.text + "'"));
    }
  }
  // Every operator node between formulas counts towards kMaxFormulaOperators.
  Formula counted(Formula f, int column) {
    if (f.op != TemporalOp::Atom && ++operators_ > kMaxFormulaOperators)
      throw ExprError(column, "formula too long at column " + std::to_string(column) + ": at most " + std::to_string(kMaxFormulaOperators) +
                                  " operators between temporal formulas");
    return f;
  }
  int lookup(const Token& t) const {
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == t.text) return static_cast<int>(i);
    std::string known;
    for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
    throw ExprError(t.column, "unknown task '" + t.text + "' at column " + std::to_string(t.column) + "; known tasks: " + (known.empty() ? "none" : known));
  }

  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  int operators_ = 0;
  const std::vector<std::string>& names_;
};

int precedence(TemporalOp op) {
  switch (op) {
    case TemporalOp::Or: return 1;
    case TemporalOp::And: return 2;
    case TemporalOp::Until: return 3;
    default: return 4;
  }
}

void print(const Formula& f, const std::vector<std::string>& names, Notation n, std::ostringstream& out) {
  auto child = [&](const Formula& c, bool paren) {
    if (paren) out << "(";
    print(c, names, n, out);
    if (paren) out << ")";
  };
  const bool u = n == Notation::Unicode;
  switch (f.op) {
    case TemporalOp::Atom: {
      const std::string e = print_expr(f.atom, names, n);
      const bool bare = f.atom.op == Op::Base || f.atom.op == Op::Top || f.atom.op == Op::Bottom || f.atom.op == Op::Not;
      out << (bare ? e : "(" + e + ")");
      return;
    }
    case TemporalOp::Not: out << (u ? "¬" : "!"); child(*f.lhs, precedence(f.lhs->op) < 4); return;
    case TemporalOp::Next: out << "X "; child(*f.lhs, precedence(f.lhs->op) < 4); return;
    case TemporalOp::Eventually: out << "F "; child(*f.lhs, precedence(f.lhs->op) < 4); return;
    case TemporalOp::Always: out << "G "; child(*f.lhs, precedence(f.lhs->op) < 4); return;
    case TemporalOp::Until:
      child(*f.lhs, precedence(f.lhs->op) <= 3);
      out << " U ";
      child(*f.rhs, precedence(f.rhs->op) < 3);
      return;
    case TemporalOp::And:
    case TemporalOp::Or: {
      const int p = precedence(f.op);
      child(*f.lhs, precedence(f.lhs->op) < p);
      out << (f.op == TemporalOp::And ? (u ? " ∧ " : " & ") : (u ? " ∨ " : " | "));
      child(*f.rhs, precedence(f.rhs->op) <= p);
      return;
    }
  }
}

}  // namespace

Formula parse_formula(const std::string& text, const std::vector<std::string>& names) { return FormulaParser(text, names).parse(); }

bool is_temporal(const Formula& f) {
  if (f.op == TemporalOp::Next || f.op == TemporalOp::Eventually || f.op == TemporalOp::Always || f.op == TemporalOp::Until) return true;
  return (f.lhs && is_temporal(*f.lhs)) || (f.rhs && is_temporal(*f.rhs));
}

std::string print_formula(const Formula& f, const std::vector<std::string>& names, Notation n) {
  std::ostringstream out;
  print(f, names, n, out);
  return out.str();
}

}  // namespace ta
