#!/usr/bin/env python3
"""Clicks every widget fsot-studio records in --test-layout mode and checks that the app is
alive after each click.

    click_every_widget.py [--scene-specific] STUDIO WORKDIR SCENE_ARGS...
    e.g. click_every_widget.py build/app/studio/fsot-studio out/click --preset two-class

The studio writes the screen rectangle of every clickable widget (buttons, checkboxes,
combos, menu headers and items, list rows, sliders, text fields, curve handles) to its
layout file each frame, under stable names ("classes.add_class", "menu.file.open",
"curve.0.handle.1"). This script drives the real window with xdotool:

1. It collects the widgets of the start state, scrolling each panel to reach those below
   its fold.
2. For each one it clicks it (curve handles also with the right button), checks that the
   app still renders frames, then clicks each widget the click revealed (menu items, combo
   entries, popup and dialog buttons, an expanded section's controls), and one level further
   (a dialog opened from a menu), replaying the clicks that lead there.
3. Between clicks it brings the app back to the start state: it cancels dialogs, closes
   menus, popups and floating windows, leaves text fields and undoes every scene edit.
   A click that quits the app (Quit, Discard in the unsaved-changes prompt) must exit with
   status 0; the app is restarted and the walk goes on.

With --scene-specific the walk leaves out what is the same on every scene, which the full walk
of the default scene covers: the controls of a dialog (file dialogs and prompts: the dialog is
opened and cancelled) and the items of the Presets menu (each replaces the scene, whatever it
was); and of widgets that differ only in an index (a class's row, a curve's handle) it clicks
the first and the last. Every other widget of the scene's start state, and what it reveals
elsewhere, is still clicked.

A crash, a sanitizer report (the process ends with a non-zero status) or a hang (no new frame
within the timeout) fails the test, naming the clicks that led there.
"""

import json
import os
import re
import subprocess
import sys
import time

FRAME_TIMEOUT = float(os.environ.get("CLICK_FRAME_TIMEOUT", "60"))
MAX_CHILDREN = 60  # widgets explored under one click (a long file listing is cut)
MAX_DEPTH = 2      # clicks after the one from the start state


class Failure(Exception):
    pass


class QuitByClick(Exception):
    """The click asked the app to quit, and it did, cleanly."""


class Studio:
    def __init__(self, studio, work, scene_args):
        self.studio = studio
        self.work = work
        self.scene_args = scene_args
        self.layout_path = os.path.join(work, "layout.json")
        self.log_path = os.path.join(work, "log.txt")
        self.proc = None
        self.wid = None
        self.starts = 0

    # -- process --------------------------------------------------------------------------
    def start(self):
        if os.path.exists(self.layout_path):
            os.remove(self.layout_path)
        env = dict(os.environ)
        env["XDG_CONFIG_HOME"] = os.path.join(self.work, "config")
        log = open(self.log_path, "ab")
        log.write(b"\n=== start %d\n" % self.starts)
        log.flush()
        self.proc = subprocess.Popen(
            [self.studio, *self.scene_args, "--test-layout", self.layout_path, "--budget", "4",
             "--file-dialog", "builtin", "--save-path", os.path.join(self.work, "saved.json")],
            stdout=log, stderr=log, cwd=self.work, env=env)
        self.starts += 1
        out = subprocess.run(["xdotool", "search", "--sync", "--onlyvisible", "--pid",
                              str(self.proc.pid)], capture_output=True, text=True, timeout=60)
        ids = out.stdout.split()
        if not ids:
            raise Failure("the studio opened no window")
        self.wid = ids[-1]
        # The layout settles in the first frames (the optimizer panel fits its content).
        self.wait_frame(10)

    def stop(self):
        if self.proc and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()

    def log_tail(self, lines=60):
        try:
            with open(self.log_path, errors="replace") as f:
                return "".join(f.readlines()[-lines:])
        except OSError:
            return ""

    def check_running(self, what):
        rc = self.proc.poll()
        if rc is None:
            return
        if rc == 0:
            raise QuitByClick()
        raise Failure("the studio died (status %d) after %s\n%s" % (rc, what, self.log_tail()))

    # -- layout ---------------------------------------------------------------------------
    def layout(self):
        for _ in range(50):
            try:
                with open(self.layout_path) as f:
                    return json.load(f)
            except (OSError, ValueError):
                time.sleep(0.02)
        raise Failure("cannot read the layout file")

    def wait_frame(self, frame, what="start"):
        """Waits until the app has drawn `frame`; input wakes an app that idles."""
        deadline = time.time() + FRAME_TIMEOUT
        nudge = 0
        while time.time() < deadline:
            self.check_running(what)
            try:
                with open(self.layout_path) as f:
                    j = json.load(f)
                if j["frame"] >= frame:
                    return j
            except (OSError, ValueError, KeyError):
                pass
            time.sleep(0.02)
            nudge += 1
            if nudge % 10 == 0 and self.wid:
                # A paused, idle app draws only on input: move the pointer by a pixel.
                subprocess.run(["xdotool", "mousemove_relative", "--", "1", "0"])
                subprocess.run(["xdotool", "mousemove_relative", "--", "-1", "0"])
        raise Failure("the studio drew no frame for %.0f s after %s (hung?)\n%s"
                      % (FRAME_TIMEOUT, what, self.log_tail()))

    def settle(self, what, frames=3):
        """A click shows over a few frames (press, release, the popup it opens)."""
        return self.wait_frame(self.layout()["frame"] + frames, what)

    # -- input ----------------------------------------------------------------------------
    def centre(self, layout, name):
        r = layout["rects"][name]
        return int((r[0] + r[2]) / 2), int((r[1] + r[3]) / 2)

    def move(self, x, y):
        subprocess.run(["xdotool", "mousemove", "--window", self.wid, str(x), str(y)], check=True)

    def click(self, name, button=1, what=None):
        layout = self.layout()
        x, y = self.centre(layout, name)
        self.move(x, y)
        subprocess.run(["xdotool", "click", str(button)], check=True)
        return self.settle(what or name)

    def key(self, keys, what):
        subprocess.run(["xdotool", "key", "--window", self.wid, keys], check=True)
        return self.settle(what)

    def scroll(self, panel, notches):
        layout = self.layout()
        x, y = self.centre(layout, panel)
        self.move(x, y)
        button = "5" if notches > 0 else "4"
        for _ in range(abs(notches)):
            subprocess.run(["xdotool", "click", button], check=True)
        return self.settle("scrolling " + panel, 2)


def widgets(layout):
    return layout.get("widgets", {})


def shape(name):
    """"classes.row.2.remove" -> "classes.row.#.remove": one widget of a kind seen before."""
    return re.sub(r"\.\d+(?=\.|$)", ".#", name)


LAST_INDEX = re.compile(r"\.(\d+)(?=(\.[^.\d][^.]*)*$)")


def first_and_last_of_each_shape(names):
    """Of the widgets that differ only in their last index ("classes.row.#.remove",
    "curve.0.handle.#"), those of the lowest and the highest: the edges where index mistakes
    show."""
    groups = {}
    for n in names:
        m = LAST_INDEX.search(n)
        key = (n[:m.start()] + ".#" + n[m.end():]) if m else n
        groups.setdefault(key, []).append((int(m.group(1)) if m else 0, n))
    kept = set()
    for group in groups.values():
        group.sort()
        kept.update((group[0][1], group[-1][1]))
    return [n for n in names if n in kept]


def panel_of(layout, name):
    r = layout["rects"][name]
    cx, cy = (r[0] + r[2]) / 2, (r[1] + r[3]) / 2
    for p in ("panel.classes", "panel.spectra", "panel.optimizer"):
        q = layout["rects"].get(p)
        if q and q[0] <= cx <= q[2] and q[1] <= cy <= q[3]:
            return p
    return None


class Walk:
    def __init__(self, studio, scene_specific=False):
        self.s = studio
        self.scene_specific = scene_specific
        self.base = None
        self.places = {}  # widget -> (panel, notches down from the top)
        self.clicks = 0
        self.skipped = []
        self.base_shapes = set()

    # -- the start state ------------------------------------------------------------------
    def discover(self):
        layout = self.s.layout()
        self.base = layout["state"]
        if layout.get("duplicates"):
            raise Failure("widget names recorded twice: %s" % layout["duplicates"])
        for name in widgets(layout):
            self.places[name] = (panel_of(layout, name), 0)
        for panel in ("panel.classes", "panel.spectra", "panel.optimizer"):
            if panel not in layout["rects"]:
                continue
            seen = set(widgets(layout))
            for notch in range(1, 25):
                after = self.s.scroll(panel, 1)
                names = set(widgets(after))
                for n in names - set(self.places):
                    self.places[n] = (panel, notch)
                if names == seen:
                    break
                seen = names
            self.s.scroll(panel, -40)
        self.base_shapes = {shape(n) for n in self.places}
        return sorted(self.places)

    def ensure_visible(self, name):
        if name in widgets(self.s.layout()):
            return True
        panel, notches = self.places.get(name, (None, 0))
        if panel is None:
            return False
        self.s.scroll(panel, -40)
        if notches:
            self.s.scroll(panel, notches)
        if name in widgets(self.s.layout()):
            return True
        for _ in range(12):  # the content moved: look further down
            if name in widgets(self.s.scroll(panel, 1)):
                return True
        return False

    # -- back to the start state ----------------------------------------------------------
    def restore(self, what):
        for attempt in range(10):
            layout = self.s.layout()
            w = widgets(layout)
            state = layout["state"]
            if state["modal"]:
                if "dialog.cancel" not in w:
                    if attempt < 3:  # a dialog opening: its widgets show a frame later
                        self.s.settle("waiting for dialog '%s' after %s" % (state["modal"], what))
                        continue
                    raise Failure("dialog '%s' shows no Cancel after %s (widgets: %s)"
                                  % (state["modal"], what, sorted(w)))
                self.s.click("dialog.cancel", what="cancelling a dialog after " + what)
                continue
            floating = [n for n in w if n.startswith("window.") and n.endswith(".close")]
            if floating:
                self.s.click(floating[0], what="closing a window after " + what)
                continue
            # Clicking plain text closes menus and popups and leaves any text field.
            if state["popup"] or state["typing"]:
                self.s.click("status.summary", what="closing popups after " + what)
                continue
            if layout["state"]["undo_depth"] > self.base["undo_depth"]:
                self.s.key("ctrl+z", "undoing " + what)
                continue
            if layout["state"]["undo_depth"] < self.base["undo_depth"] or \
                    layout["state"]["scene"] != self.base["scene"]:
                self.restart("the scene changed after " + what)
                return
            # The class editors show the class they showed at the start.
            row = "classes.row.%d.color" % self.base["selected_class"]
            if layout["state"]["selected_class"] != self.base["selected_class"] and \
                    self.ensure_visible(row):
                self.s.click(row, what="selecting the first class after " + what)
                continue
            return
        raise Failure("cannot get back to the start state after %s" % what)

    def restart(self, why):
        print("  restart: %s" % why, flush=True)
        self.s.stop()
        self.s.start()

    # -- clicking -------------------------------------------------------------------------
    def click(self, path, button):
        """Replays `path` from the start state (skipping steps already shown) and clicks its
        last widget; returns the widgets that click revealed and the clicked widget's kind,
        or None when a step cannot be reached."""
        what = " > ".join(path) + (" (right button)" if button == 3 else "")
        before, kind = set(), None
        for k, name in enumerate(path):
            last = k == len(path) - 1
            if not last and path[k + 1] in widgets(self.s.layout()):
                continue
            if not self.ensure_visible(name):
                return None
            layout = self.s.layout()
            before, kind = set(widgets(layout)), widgets(layout)[name]
            self.s.click(name, button if last else 1, what)
            self.clicks += 1
        after = self.s.layout()
        if after.get("duplicates"):
            raise Failure("widget names recorded twice after %s: %s" % (what, after["duplicates"]))
        return sorted(set(widgets(after)) - before), kind

    def explore(self, path, button=1):
        what = " > ".join(path)
        kind = None
        folds = path[-1].endswith(".header")
        if folds:  # what the section shows while it is unfolded, the header aside
            prefix = path[-1][:-len("header")]
            body = {n for n in widgets(self.s.layout()) if n.startswith(prefix)} - {path[-1]}
        try:
            result = self.click(path, button)
            if result is None:
                self.skipped.append(what)
                self.restore(what)
                return
            revealed, kind = result
            # Widgets of a kind the walk clicks anyway (another class's row, a new section)
            # are left to it; a popup's entries, a dialog's buttons and new controls are not.
            revealed = [n for n in revealed if shape(n) not in self.base_shapes]
            if self.scene_specific and not self.depends_on_scene(path):
                revealed = []
            if len(path) <= MAX_DEPTH:
                for child in revealed[:MAX_CHILDREN]:
                    self.restore(what)
                    self.explore(path + [child])
            self.restore(what)
            # A section header folds its section (a view state, no undo): unfold it again,
            # if the click did fold it (a click does not always register; widgets on the
            # header's line, such as its close button, stay).
            if folds and body and self.ensure_visible(path[-1]) and \
                    not body <= set(widgets(self.s.layout())):
                self.s.click(path[-1], what="unfolding after " + what)
        except QuitByClick:
            print("  quit by %s" % what, flush=True)
            self.s.start()
        # Curve handles also take the right button (it removes a control point).
        if button == 1 and kind == "handle":
            self.explore(path, 3)

    def depends_on_scene(self, path):
        """What a click revealed can depend on the scene, unless it is a dialog's controls or
        the Presets menu's items (see --scene-specific)."""
        return path[0] != "menu.presets" and not self.s.layout()["state"]["modal"]

    def run(self, names):
        if self.scene_specific:
            names = first_and_last_of_each_shape(names)
        # Closing a view (a spectrum section) is no scene edit, so no undo brings it back: the
        # closes come last, after the view's other controls were clicked.
        names = sorted(names, key=lambda n: n.endswith(".close"))
        for name in names:
            if name.startswith(("dialog.", "window.")):
                continue
            t0, c0 = time.time(), self.clicks
            self.explore([name])
            print("  %-40s %3d clicks %5.1f s" % (name, self.clicks - c0, time.time() - t0),
                  flush=True)


def absolute_images(target, folder):
    if target.get("type") == "image" and not os.path.isabs(target.get("path", "/")):
        target["path"] = os.path.normpath(os.path.join(folder, target["path"]))
    for component in target.get("components", []):
        absolute_images(component.get("target", {}), folder)


def copy_scene(path, work):
    """The walk saves scenes (Save, the unsaved-changes prompt): it works on a copy, never on
    the repository's file; image paths are made absolute so that the copy still finds them."""
    with open(path) as f:
        scene = json.load(f)
    for c in scene.get("classes", []):
        absolute_images(c.get("target", {}), os.path.dirname(os.path.abspath(path)))
    copy = os.path.join(work, os.path.basename(path))
    with open(copy, "w") as f:
        json.dump(scene, f, indent=1)
    return copy


def main():
    args = sys.argv[1:]
    scene_specific = bool(args) and args[0] == "--scene-specific"
    if scene_specific:
        args = args[1:]
    if len(args) < 3:
        print(__doc__)
        return 2
    studio, work, scene_args = args[0], args[1], args[2:]
    os.makedirs(work, exist_ok=True)
    scene_args = [copy_scene(a, work) if k > 0 and scene_args[k - 1] == "--scene" else a
                  for k, a in enumerate(scene_args)]
    s = Studio(os.path.abspath(studio), os.path.abspath(work), scene_args)
    start = time.time()
    try:
        s.start()
        walk = Walk(s, scene_specific)
        names = walk.discover()
        print("%s: %d widgets in the start state" % (" ".join(scene_args), len(names)),
              flush=True)
        walk.run(names)
        # Last, quit as a person would; the app must end cleanly (sanitizers report at exit).
        walk.restore("the walk")
        s.key("ctrl+q", "Ctrl+Q")
        layout = s.layout()
        if layout["state"]["modal"] and "dialog.discard" in widgets(layout):
            s.click("dialog.discard")
        try:
            rc = s.proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            raise Failure("Ctrl+Q did not end the studio")
        if rc != 0:
            raise Failure("the studio ended with status %d\n%s" % (rc, s.log_tail()))
    except Failure as e:
        s.stop()
        print("FAIL: %s" % e)
        return 1
    except QuitByClick:
        pass
    finally:
        s.stop()
    print("PASS: %d clicks in %.0f s, %d starts; not reached: %s"
          % (walk.clicks, time.time() - start, s.starts, walk.skipped or "none"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
