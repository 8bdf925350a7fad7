// A map document's expression and its zero-shot result: a Boolean task composed from the EVFs,
// or a temporal formula compiled to its automaton (the views judge it on the worker).
#include <algorithm>

#include "algebra/algebra.hpp"
#include "evf/evf_algebra.hpp"
#include "map_content.hpp"
#include "support/file_access.hpp"
#include "temporal/formula.hpp"
#include "temporal_views.hpp"

namespace ta::app {

bool MapContent::parse_expression(const std::string& text) {
  try {
    expr_.expr = parse_expr(text, bases_.names);
    expr_.automaton.reset();
    return true;
  } catch (const ExprError& boolean) {
    // not a Boolean task: a temporal formula? Its parser's error is shown when it read further
    try {
      const Formula f = parse_formula(text, bases_.names);
      if (!is_temporal(f)) throw boolean;
      expr_.automaton = std::make_shared<const Automaton>(compile_automaton(f, bases_.sets, world_->domain.goal_count()));
      return true;
    } catch (const ExprError& temporal) {
      const ExprError& e = temporal.column() > boolean.column() ? temporal : boolean;
      expr_.error = {shown_error(e), 0, e.column()};
    } catch (const TemporalTaskError& refused) {  // it reads, but means nothing here or is too large
      expr_.error = {refused.what(), 0, 0};
    }
    return false;
  }
}

bool MapContent::compose(const std::string& text, bool to_history) {
  expr_.text = text;
  if (!parse_expression(text)) return false;
  expr_.error = {};
  const std::string canonical = expr_.automaton ? text : print_expr(*expr_.expr, bases_.names);
  if (!to_history) {
    recompose();
    return true;
  }
  history_.erase(std::remove(history_.begin(), history_.end(), canonical), history_.end());
  history_.insert(history_.begin(), canonical);
  if (history_.size() > 30) history_.pop_back();
  recompose();
  return true;
}

void MapContent::recompose() {
  ++result_version_;
  composed_.reset();
  if (!trained_ || !expr_.expr || expr_.automaton) return;
  std::vector<const Evf*> ptrs;
  for (const auto& b : trained_->bases) ptrs.push_back(&b);
  composed_ = ta::compose(*expr_.expr, ptrs, trained_->sup, trained_->inf);
}

std::optional<GoalSet> MapContent::composed_goals() const {
  if (!expr_.expr || expr_.automaton) return std::nullopt;
  return evaluate(*expr_.expr, GoalSetAlgebra{world_->domain.goal_count(), &bases_.sets});
}

std::string MapContent::composed_title() const {
  if (expr_.automaton) return figures::with_symbols(expr_.text);
  return expr_.expr ? print_expr(*expr_.expr, bases_.names, Notation::Unicode) : "(none)";
}

std::string MapContent::picked_expression(bool* expressible) const {
  const Expressibility ex = lattice_->express(picked_);
  *expressible = ex.expressible;
  if (ex.expressible) return print_expr(ex.expression->expr, bases_.names, Notation::Unicode) + (ex.expression->exact ? "" : "   (not proven minimal)");
  const GridMap& m = world_->map();
  if (ex.inseparable.empty()) return "not expressible with these base tasks";
  const auto [b, d] = ex.inseparable.front();
  return "not expressible with these base tasks: no base task separates " + m.goal_label(b) + " and " + m.goal_label(d);
}

}  // namespace ta::app
