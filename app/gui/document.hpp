#pragma once
// What the app shows: one document at a time, of any kind (a map, the object game), each with its
// content, its four panels, its workers' jobs and their snapshots. App holds a stack of them (the
// game opens over the map it was opened from, and closing it shows that map again) and knows
// nothing of their kinds.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "ui_context.hpp"
#include "views.hpp"

namespace ta::app {

class Document;

// What a command makes of the document: it stays, opens another over it, is replaced by one,
// or closes (the one beneath shows again).
struct Next {
  enum class Step { Stay, Open, Replace, Close } step = Step::Stay;
  std::unique_ptr<Document> document;  // Open, Replace
  static Next stay() { return {}; }
  static Next open(std::unique_ptr<Document> d) { return {Step::Open, std::move(d)}; }
  static Next replace(std::unique_ptr<Document> d) { return {Step::Replace, std::move(d)}; }
  static Next close() { return {Step::Close, nullptr}; }
};

class Document {
 public:
  virtual ~Document() = default;

  // Takes in what the workers published since the last frame (before any panel draws).
  virtual void poll() = 0;
  // Draws the panels that show, each after place(i) put it in its slot (Domain, Base tasks,
  // Compose, View) and said it shows (in presentation only the View panel does).
  virtual void draw(const UiContext& ui, const std::function<bool(int)>& place, Commands& out) = 0;
  // A command of the panels, the menus or the keys; those of other kinds are ignored.
  virtual Next apply(const Command& c) = 0;
  // A file dropped or chosen in File > Open; false when it is not this kind's (the document
  // beneath may open it).
  virtual bool open(const std::string& path) = 0;

  // --- the File menu: which dialogs apply, the name they suggest, and what a chosen path does
  virtual bool offers(cmd::Dialog d) const = 0;
  virtual std::string suggested_name(cmd::Dialog) const { return ""; }
  virtual void file_action(cmd::Dialog d, const std::string& path) = 0;
  virtual bool can_undo() const { return false; }
  virtual bool can_redo() const { return false; }
  // The View menu's entries.
  virtual void view_menu(Commands& out) const = 0;

  // --- the current view
  virtual const ViewFigure& figure() = 0;  // what Export writes
  virtual const render::Style& figure_style() const = 0;  // its text scale as last drawn, for mapping clicks
  // The trajectories animated: one figure per step of the longest episode, the first with every
  // episode at its start; empty when the trajectories are not the current view.
  virtual std::vector<ViewFigure> animation_frames() = 0;

  // --- for the frame loop
  virtual bool idle() const = 0;       // nothing computes or waits: what is on screen is final
  virtual bool animating() const = 0;  // something moves by itself: keep drawing
  virtual bool playing() const = 0;    // an animation plays (drawn at full frame rate)
  virtual std::string status() const = 0;  // the status bar's text

 protected:
  // notice: the window's one-line message, which the document's actions set ("error: ..." on failure)
  explicit Document(std::string& notice) : notice_(notice) {}
  std::string& notice_;
};

}  // namespace ta::app
