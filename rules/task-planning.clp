; SPDX-License-Identifier: Apache-2.0
;;; Task-level planning: the optimal sequence becomes a list of robot tasks.
;;;
;;; After Mishra and Deb 2017 section 2.3 (the knowledge-based task planner in CLIPS whose output Figure 9
;;; shows): for every step of the sequence, change the tool or gripper when the step needs
;;; another one, reorient the fixture when the assembly direction changes, then pick the part
;;; from its rack slot and insert it on the fixture, fasten it when it is a fastener, release and
;;; retreat. The base part is clamped by the fixture (Figure 9: open fixture, place, close
;;; fixture). A radial part of an enclosed shell (Song et al. 2014 section 3.2, direction ±YRa)
;;; comes in along X through the shell's side onto the axis, then along Y, and leaves the same way.
;;;
;;; Departures from the paper, whose parts are single items held by grippers:
;;; - a part of several items (a bolt set of 4) is picked, inserted and fastened item by item,
;;;   each at its own mounting position (task slot item, 1..count);
;;; - a step whose tool is not a gripper (a socket wrench, a screwdriver, a rivet gun: the
;;;   plan-step's holder is tool) takes the part onto the tool itself, so it never calls the
;;;   gripper routines.
;;;
;;; The planner asserts one plan-step fact per step (tool and direction already chosen by the
;;; sequence evaluation), a cell fact, and (cursor (step 1) (phase start)); the rules walk the
;;; steps phase by phase and assert task facts numbered in order. The C++ side turns tasks into
;;; motions; no decision about what to do is taken there.

(deftemplate MAIN::plan-step
   (slot index (type INTEGER))
   (slot part (type INTEGER))
   (slot name (type STRING))
   (slot kind (type SYMBOL) (allowed-symbols functional fastener))
   (slot base (type SYMBOL) (allowed-symbols yes no) (default no))
   (slot tool (type STRING))
   (slot direction (type SYMBOL))
   (slot operation (type SYMBOL))
   (slot count (type INTEGER) (default 1))
   (slot holder (type SYMBOL) (allowed-symbols gripper tool) (default gripper))
   (slot via (type SYMBOL) (default none)))

(deftemplate MAIN::cell
   (slot rotating-fixture (type SYMBOL) (allowed-symbols yes no))
   (slot steps (type INTEGER)))

(deftemplate MAIN::robot-state
   (slot tool (type STRING) (default ""))
   (slot direction (type SYMBOL) (default none)))

(deftemplate MAIN::cursor
   (slot step (type INTEGER))
   (slot phase (type SYMBOL))
   (slot item (type INTEGER) (default 1)))

(deftemplate MAIN::task
   (slot n (type INTEGER))
   (slot step (type INTEGER))
   (slot type (type SYMBOL))
   (slot part (type INTEGER) (default 0))
   (slot target (type STRING) (default ""))
   (slot tool (type STRING) (default ""))
   (slot from (type STRING) (default ""))
   (slot direction (type SYMBOL) (default none))
   (slot via (type SYMBOL) (default none))
   (slot repeat (type INTEGER) (default 1))
   (slot item (type INTEGER) (default 0)))

(defglobal MAIN ?*tasks* = 0)

(deffunction MAIN::emit-task (?step ?type ?part ?target ?tool ?from ?direction ?via ?repeat ?item)
   (bind ?*tasks* (+ ?*tasks* 1))
   (assert (task (n ?*tasks*) (step ?step) (type ?type) (part ?part) (target ?target) (tool ?tool)
                 (from ?from) (direction ?direction) (via ?via) (repeat ?repeat) (item ?item))))

;; A task of the whole step or the robot (no item).
(deffunction MAIN::emit (?step ?type ?part ?target ?tool ?from ?direction ?repeat)
   (emit-task ?step ?type ?part ?target ?tool ?from ?direction none ?repeat 0))

;; A task on one item of the step's part.
(deffunction MAIN::emit-item (?step ?type ?part ?target ?direction ?item)
   (emit-task ?step ?type ?part ?target "" "" ?direction none 1 ?item))

;; A motion at the fixture of a radial part, which also moves along ?via.
(deffunction MAIN::emit-via (?step ?type ?part ?direction ?via ?item)
   (emit-task ?step ?type ?part "fixture" "" "" ?direction ?via 1 ?item))

(deffunction MAIN::advance (?cursor ?step ?phase)
   (retract ?cursor)
   (assert (cursor (step ?step) (phase ?phase))))

(deffunction MAIN::advance-item (?cursor ?step ?phase ?item)
   (retract ?cursor)
   (assert (cursor (step ?step) (phase ?phase) (item ?item))))

(defrule MAIN::reset-task-counter
   (declare (salience 100))
   (cell)
   (not (task))
   =>
   (bind ?*tasks* 0))

;;; ---- start of a step: the tool

;; The first tool is mounted before anything else, from the tool changer.
(defrule MAIN::mount-first-tool
   ?c <- (cursor (step 1) (phase start))
   (plan-step (index 1) (tool ?t))
   ?r <- (robot-state (tool ""))
   =>
   (emit 0 mount-tool 0 (str-cat "changer:" ?t) ?t "" none 1)
   (modify ?r (tool ?t))
   (advance ?c 1 orient))

(defrule MAIN::change-tool
   "A step whose tool differs from the one on the robot starts with a tool change."
   ?c <- (cursor (step ?k) (phase start))
   (plan-step (index ?k) (tool ?t))
   ?r <- (robot-state (tool ?old&~""&~?t))
   =>
   (emit ?k tool-change 0 (str-cat "changer:" ?t) ?t ?old none 1)
   (modify ?r (tool ?t))
   (advance ?c ?k orient))

(defrule MAIN::keep-tool
   ?c <- (cursor (step ?k) (phase start))
   (plan-step (index ?k) (tool ?t))
   (robot-state (tool ?t))
   =>
   (advance ?c ?k orient))

;;; ---- the direction

;; The fixture is loaded in the first step's direction: that is a set-up, not a reorientation.
(defrule MAIN::first-direction
   ?c <- (cursor (step ?k) (phase orient))
   (plan-step (index ?k) (direction ?d))
   ?r <- (robot-state (direction none))
   =>
   (modify ?r (direction ?d))
   (advance ?c ?k pick))

(defrule MAIN::reorient-fixture
   "A change of assembly direction turns the fixture (a positioner axis) to present the new one."
   ?c <- (cursor (step ?k) (phase orient))
   (plan-step (index ?k) (direction ?d))
   (cell (rotating-fixture yes))
   ?r <- (robot-state (direction ?old&~none&~?d))
   =>
   (emit ?k reorient-fixture 0 "fixture" "" (str-cat ?old) ?d 1)
   (modify ?r (direction ?d))
   (advance ?c ?k pick))

(defrule MAIN::reorient-wrist
   "Without a positioner the robot turns its wrist to approach along the new direction."
   ?c <- (cursor (step ?k) (phase orient))
   (plan-step (index ?k) (direction ?d))
   (cell (rotating-fixture no))
   ?r <- (robot-state (direction ?old&~none&~?d))
   =>
   (emit ?k reorient-wrist 0 "fixture" "" (str-cat ?old) ?d 1)
   (modify ?r (direction ?d))
   (advance ?c ?k pick))

(defrule MAIN::same-direction
   ?c <- (cursor (step ?k) (phase orient))
   (plan-step (index ?k) (direction ?d))
   (robot-state (direction ?d))
   =>
   (advance ?c ?k pick))

;;; ---- pick the part (Mishra and Deb 2017 Figure 9, lines 2-15)

(defrule MAIN::start-part
   ?c <- (cursor (step ?k) (phase pick) (item 1))
   (plan-step (index ?k) (part ?p))
   =>
   (emit ?k init ?p "" "" "" none 1)
   (emit ?k move-safe ?p "safe" "" "" none 1)
   (advance-item ?c ?k take 1))

(defrule MAIN::next-item
   "The next item of a set is taken from the same rack slot, straight after the previous one."
   ?c <- (cursor (step ?k) (phase pick) (item ?i&:(> ?i 1)))
   =>
   (advance-item ?c ?k take ?i))

(defrule MAIN::take-with-gripper
   ?c <- (cursor (step ?k) (phase take) (item ?i))
   (plan-step (index ?k) (part ?p) (holder gripper))
   =>
   (bind ?slot (str-cat "rack:" ?p))
   (emit-item ?k move-above ?p ?slot none ?i)
   (emit-item ?k open-gripper ?p "" none ?i)
   (emit-item ?k approach ?p ?slot none ?i)
   (emit-item ?k close-gripper ?p "" none ?i)
   (emit-item ?k lift ?p ?slot none ?i)
   (advance-item ?c ?k place ?i))

(defrule MAIN::take-with-tool
   "A tool that is not a gripper takes the part onto itself (a magnetic socket, a bit, a feeding gun)."
   ?c <- (cursor (step ?k) (phase take) (item ?i))
   (plan-step (index ?k) (part ?p) (holder tool))
   =>
   (bind ?slot (str-cat "rack:" ?p))
   (emit-item ?k move-above ?p ?slot none ?i)
   (emit-item ?k approach ?p ?slot none ?i)
   (emit-item ?k lift ?p ?slot none ?i)
   (advance-item ?c ?k place ?i))

;;; ---- place it (Figure 9, lines 16-25)

(defrule MAIN::place-base
   "The base is clamped: open the fixture, place the part, close the fixture."
   ?c <- (cursor (step ?k) (phase place) (item ?i))
   (plan-step (index ?k) (part ?p) (base yes) (direction ?d))
   =>
   (emit-item ?k move-above-fixture ?p "fixture" ?d ?i)
   (emit-item ?k open-fixture ?p "fixture" none ?i)
   (emit-item ?k place ?p "fixture" ?d ?i)
   (emit-item ?k close-fixture ?p "fixture" none ?i)
   (advance-item ?c ?k release ?i))

(defrule MAIN::insert-part
   "Every other part goes in linearly along its assembly direction."
   ?c <- (cursor (step ?k) (phase place) (item ?i))
   (plan-step (index ?k) (part ?p) (base no) (direction ?d) (via none))
   =>
   (emit-item ?k move-above-fixture ?p "fixture" ?d ?i)
   (emit-item ?k insert ?p "fixture" ?d ?i)
   (advance-item ?c ?k fasten ?i))

(defrule MAIN::insert-radially
   "A radial part goes to the shell's side, moves along ?x onto the axis, then along its direction."
   ?c <- (cursor (step ?k) (phase place) (item ?i))
   (plan-step (index ?k) (part ?p) (base no) (direction ?d) (via ?x&~none))
   =>
   (emit-via ?k move-to-side ?p ?d ?x ?i)
   (emit-via ?k enter-radially ?p ?d ?x ?i)
   (emit-via ?k insert ?p ?d ?x ?i)
   (advance-item ?c ?k fasten ?i))

(defrule MAIN::fasten-screw
   "Screws and bolts are driven where they were inserted, each item of a set at its own place."
   ?c <- (cursor (step ?k) (phase fasten) (item ?i))
   (plan-step (index ?k) (part ?p) (operation screw) (direction ?d))
   =>
   (emit-item ?k fasten ?p "fixture" ?d ?i)
   (advance-item ?c ?k release ?i))

(defrule MAIN::fasten-rivet
   "Rivets are set by the rivet gun, each where it was inserted."
   ?c <- (cursor (step ?k) (phase fasten) (item ?i))
   (plan-step (index ?k) (part ?p) (operation rivet) (direction ?d))
   =>
   (emit-item ?k rivet ?p "fixture" ?d ?i)
   (advance-item ?c ?k release ?i))

(defrule MAIN::press-fit
   "Bearings and other press fits get a pressing dwell."
   ?c <- (cursor (step ?k) (phase fasten) (item ?i))
   (plan-step (index ?k) (part ?p) (operation press) (direction ?d))
   =>
   (emit-item ?k press ?p "fixture" ?d ?i)
   (advance-item ?c ?k release ?i))

(defrule MAIN::no-fastening
   ?c <- (cursor (step ?k) (phase fasten) (item ?i))
   (plan-step (index ?k) (operation ?o&~screw&~rivet&~press))
   =>
   (advance-item ?c ?k release ?i))

;;; ---- release and retreat, then the next item or the next step

(defrule MAIN::release-and-retreat
   ?c <- (cursor (step ?k) (phase release) (item ?i))
   (plan-step (index ?k) (part ?p) (direction ?d) (via none) (holder ?h))
   =>
   (if (eq ?h gripper) then (emit-item ?k release ?p "" none ?i))
   (emit-item ?k retreat ?p "fixture" ?d ?i)
   (advance-item ?c ?k done ?i))

(defrule MAIN::release-and-leave-radially
   "The gripper leaves a radial part the way the part came in: back along the axis, then out the side."
   ?c <- (cursor (step ?k) (phase release) (item ?i))
   (plan-step (index ?k) (part ?p) (direction ?d) (via ?x&~none) (holder ?h))
   =>
   (if (eq ?h gripper) then (emit-item ?k release ?p "" none ?i))
   (emit-via ?k retreat ?p ?d ?x ?i)
   (emit-via ?k leave-radially ?p ?d ?x ?i)
   (advance-item ?c ?k done ?i))

(defrule MAIN::next-item-of-the-set
   ?c <- (cursor (step ?k) (phase done) (item ?i))
   (plan-step (index ?k) (count ?n&:(< ?i ?n)))
   =>
   (advance-item ?c ?k pick (+ ?i 1)))

(defrule MAIN::next-step
   ?c <- (cursor (step ?k) (phase done) (item ?i))
   (plan-step (index ?k) (count ?n&:(>= ?i ?n)))
   =>
   (advance ?c (+ ?k 1) start))

(defrule MAIN::finish
   ?c <- (cursor (step ?k) (phase start))
   (cell (steps ?n&:(> ?k ?n)))
   =>
   (emit (- ?k 1) move-safe 0 "safe" "" "" none 1)
   (retract ?c))
