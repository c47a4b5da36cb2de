; SPDX-License-Identifier: Apache-2.0
;;; Resource selection: a gripper for every functional part, a tool for every fastener.
;;;
;;; After Lakshman and Yatindra 2017, section "CLIPS" and Appendix [1] (Lakshman and Yatindra, under Mishra and
;;; Deb). The appendix gives gripper_selection_1 (cuboidal part, two- and three-finger flat-tip
;;; grippers: opening larger than the breadth, gripping force at least m*g/(2*mu), mu = 0.3) and
;;; tool_selection_7 to _10 (hexagonal bolts and nuts: open-end, socket and adjustable wrenches
;;; whose size equals the head size). The rest of the appendix is cut off; the rules below for
;;; other shapes and fastener types are asmplan's extension in the same form.
;;;
;;; Departures, each marked at its rule:
;;;  - a gripper carries the part shape it is made for (the paper's gripper_available template
;;;    has a shape slot; 'any' suits every shape), and the rules require it to match;
;;;  - an adjustable wrench covers a range [size_1, size_2] instead of one size;
;;;  - mu and g come from a (selection-parameters) fact the planner asserts, so an engineer can
;;;    change mu without editing the rules (asmplan select-tools --mu);
;;;  - vacuum grippers (suction and bellows cups) are asmplan's extension: the papers have none.
;;;    Their holding force must reach m g S, the vertical-lift load case of the suction-cup
;;;    makers' sizing guides (Schmalz, "Theoretical holding force of a suction cup", load case I,
;;;    at rest: S at least 1.5 for smooth, dense surfaces, 2 or more for rough or oiled ones);
;;;    S is the suction_safety slot of selection-parameters (default 2).
;;;
;;; The allowed-symbols of the component and gripper_available slots are the values asmplan
;;; accepts in a product's attributes and a catalogue: `asmplan check` reads them from here and
;;; names the allowed list for any other value.
;;;
;;; The planner asserts component, gripper_available, tool_available and selection-parameters
;;; facts and reads back gripper_selected, tool_selected and rejected facts. Several resources
;;; may be selected for one part; all are kept, ranked by their preference (smaller first).

(deftemplate MAIN::selection-parameters
   (slot mu (type NUMBER) (default 0.3))
   (slot g (type NUMBER) (default 9.81))
   (slot suction_safety (type NUMBER) (default 2.0)))

(deftemplate MAIN::component
   (slot number (type INTEGER) (default ?NONE))
   (slot component_type (type SYMBOL) (allowed-symbols functional_part fastener))
   (slot name (type STRING))
   (slot mass (type NUMBER) (default 0))
   (slot shape (type SYMBOL)
         (allowed-symbols cuboidal cylindrical spherical disc_shaped flat others none) (default none))
   (slot length (type NUMBER) (default 0))
   (slot breadth (type NUMBER) (default 0))
   (slot height (type NUMBER) (default 0))
   (slot diameter (type NUMBER) (default 0))
   (slot type (type SYMBOL)                            ; fastener type
         (allowed-symbols screw bolt nut rivet washer pin none) (default none))
   (slot specification (type STRING) (default ""))
   (slot head_type (type SYMBOL)
         (allowed-symbols slotted phillips pozidriv torx hexagonal square hexagon_socket dome countersunk flat none)
         (default none))
   (slot head_size_1 (type NUMBER) (default 0))
   (slot head_size_2 (type NUMBER) (default 0)))

(deftemplate MAIN::gripper_available
   (slot number (type INTEGER))
   (slot name (type STRING))
   (slot shape (type SYMBOL)
         (allowed-symbols any cuboidal cylindrical spherical disc_shaped flat others) (default any))
   (slot max_opening (type NUMBER) (default 0))
   (slot gripping_force (type NUMBER))                 ; N; a vacuum gripper: its theoretical holding force
   (slot actuation_type (type SYMBOL) (allowed-symbols mechanical pneumatic electric hydraulic vacuum)
         (default mechanical))
   (slot fingers (type INTEGER))                       ; 0 for a vacuum gripper
   (slot finger_tiptype (type SYMBOL)
         (allowed-symbols flat adaptive v_groove soft suction_cup bellows_cup) (default flat))
   (slot cup_diameter (type NUMBER) (default 0))       ; mm, vacuum grippers
   (slot preference (type INTEGER) (default 100)))

(deftemplate MAIN::tool_available
   (slot number (type INTEGER))
   (slot name (type STRING))
   (slot assembly_type (type SYMBOL) (default robotic))
   (slot type (type SYMBOL))
   (slot size_1 (type NUMBER) (default 0))
   (slot size_2 (type NUMBER) (default 0))
   (slot preference (type INTEGER) (default 100)))

(deftemplate MAIN::gripper_selected
   (slot for_comp (type INTEGER))
   (slot name (type STRING))
   (slot rule (type SYMBOL))
   (slot preference (type INTEGER)))

(deftemplate MAIN::tool_selected
   (slot for_fastener (type INTEGER))
   (slot name (type STRING))
   (slot rule (type SYMBOL))
   (slot preference (type INTEGER)))

(deftemplate MAIN::rejected
   (slot part (type INTEGER))
   (slot resource (type STRING))
   (slot reason (type STRING)))

;;; ---------------------------------------------------------------- helper functions

(deffunction MAIN::required-force (?mass)
   "The gripping force a friction grip needs: m g / (2 mu) (Lakshman and Yatindra 2017)."
   (bind ?p (nth$ 1 (find-fact ((?s selection-parameters)) TRUE)))
   (bind ?mu (if (neq ?p nil) then (fact-slot-value ?p mu) else 0.3))
   (bind ?g (if (neq ?p nil) then (fact-slot-value ?p g) else 9.81))
   (/ (* ?mass ?g) (* 2 ?mu)))

(deffunction MAIN::required-suction-force (?mass)
   "The holding force a suction cup needs to lift the part vertically: m g S."
   (bind ?p (nth$ 1 (find-fact ((?s selection-parameters)) TRUE)))
   (bind ?safety (if (neq ?p nil) then (fact-slot-value ?p suction_safety) else 2.0))
   (bind ?g (if (neq ?p nil) then (fact-slot-value ?p g) else 9.81))
   (* ?mass ?g ?safety))

(deffunction MAIN::same-size (?a ?b)
   "Sizes are equal to within a micrometre: the paper compares them with =."
   (< (abs (- ?a ?b)) 0.001))

(deffunction MAIN::suits-shape (?gripper-shape ?part-shape)
   (or (eq ?gripper-shape any) (eq ?gripper-shape ?part-shape)))

;;; ---------------------------------------------------------------- grippers: Lakshman and Yatindra 2017 Appendix [1]

;; gripper_selection_1 of the appendix: a cuboidal part in a two-finger flat-tip gripper.
(defrule MAIN::gripper_selection_1
   (component (number ?A) (component_type functional_part) (mass ?M) (shape cuboidal) (breadth ?C))
   (gripper_available (name ?n) (shape ?gs&:(suits-shape ?gs cuboidal)) (max_opening ?b)
                      (gripping_force ?f) (fingers 2) (finger_tiptype flat|adaptive) (preference ?p))
   (test (< ?C ?b))
   (test (>= ?f (required-force ?M)))
   =>
   (assert (gripper_selected (for_comp ?A) (name ?n) (rule gripper_selection_1) (preference ?p))))

;; The appendix's second rule (printed under the same name): three fingers. Adaptive tips are
;; accepted beside flat ones (asmplan: adaptive fingers wrap flat faces as well).
(defrule MAIN::gripper_selection_2
   (component (number ?A) (component_type functional_part) (mass ?M) (shape cuboidal) (breadth ?C))
   (gripper_available (name ?n) (shape ?gs&:(suits-shape ?gs cuboidal)) (max_opening ?b)
                      (gripping_force ?f) (fingers 3) (finger_tiptype flat|adaptive) (preference ?p))
   (test (< ?C ?b))
   (test (>= ?f (required-force ?M)))
   =>
   (assert (gripper_selected (for_comp ?A) (name ?n) (rule gripper_selection_2) (preference ?p))))

;;; ---------------------------------------------------------------- grippers: asmplan's extension

;; Cylinders, discs and rings are held across their diameter: three concentric fingers, or two
;; V-groove fingers that centre them.
(defrule MAIN::gripper_round_three_finger
   (component (number ?A) (component_type functional_part) (mass ?M)
              (shape ?s&cylindrical|disc_shaped|spherical) (diameter ?D))
   (gripper_available (name ?n) (shape ?gs&:(suits-shape ?gs ?s)) (max_opening ?b) (gripping_force ?f)
                      (fingers 3) (preference ?p))
   (test (< ?D ?b))
   (test (>= ?f (required-force ?M)))
   =>
   (assert (gripper_selected (for_comp ?A) (name ?n) (rule gripper_round_three_finger) (preference ?p))))

(defrule MAIN::gripper_round_v_groove
   (component (number ?A) (component_type functional_part) (mass ?M) (shape ?s&cylindrical|spherical) (diameter ?D))
   (gripper_available (name ?n) (shape ?gs&:(suits-shape ?gs ?s)) (max_opening ?b) (gripping_force ?f)
                      (fingers 2) (finger_tiptype v_groove) (preference ?p))
   (test (< ?D ?b))
   (test (>= ?f (required-force ?M)))
   =>
   (assert (gripper_selected (for_comp ?A) (name ?n) (rule gripper_round_v_groove) (preference ?p))))

;; A bolt or pin with no drive in its head (a plain cylinder head, as CAD models often draw it)
;; is placed, not turned: its nut is what a wrench turns. It is held across its shank like a shaft.
(defrule MAIN::gripper_plain_head_fastener
   (component (number ?A) (component_type fastener) (type bolt|pin) (head_type none|flat|dome) (mass ?M)
              (shape cylindrical) (diameter ?D))
   (gripper_available (name ?n) (shape ?gs&:(suits-shape ?gs cylindrical)) (max_opening ?b) (gripping_force ?f)
                      (fingers ?k) (finger_tiptype ?tip) (preference ?p))
   (test (or (= ?k 3) (and (= ?k 2) (eq ?tip v_groove))))
   (test (< ?D ?b))
   (test (>= ?f (required-force ?M)))
   =>
   (assert (gripper_selected (for_comp ?A) (name ?n) (rule gripper_plain_head_fastener) (preference ?p))))

;; Plates, covers and bent sheet parts (U-brackets: shape others) are held across their breadth.
(defrule MAIN::gripper_flat_or_other
   (component (number ?A) (component_type functional_part) (mass ?M) (shape ?s&flat|others) (breadth ?C))
   (gripper_available (name ?n) (shape ?gs&:(suits-shape ?gs ?s)) (max_opening ?b) (gripping_force ?f)
                      (finger_tiptype flat|adaptive) (preference ?p))
   (test (< ?C ?b))
   (test (>= ?f (required-force ?M)))
   =>
   (assert (gripper_selected (for_comp ?A) (name ?n) (rule gripper_flat_or_other) (preference ?p))))

;;; ---------------------------------------------------------------- grippers: vacuum (asmplan's extension)

;; A flat suction cup seals on a face at least as wide as the cup: plates and cuboids, whose
;; breadth is their narrowest face dimension.
(defrule MAIN::gripper_vacuum_flat
   (component (number ?A) (component_type functional_part) (mass ?M) (shape ?s&flat|cuboidal) (breadth ?C))
   (gripper_available (name ?n) (shape ?gs&:(suits-shape ?gs ?s)) (fingers 0) (finger_tiptype suction_cup)
                      (cup_diameter ?d) (gripping_force ?f) (preference ?p))
   (test (>= ?C ?d))
   (test (>= ?f (required-suction-force ?M)))
   =>
   (assert (gripper_selected (for_comp ?A) (name ?n) (rule gripper_vacuum_flat) (preference ?p))))

;; A bellows cup follows a curved surface: it takes a ball whose diameter is at least the cup's.
(defrule MAIN::gripper_vacuum_spherical
   (component (number ?A) (component_type functional_part) (mass ?M) (shape spherical) (diameter ?D))
   (gripper_available (name ?n) (shape ?gs&:(suits-shape ?gs spherical)) (fingers 0) (finger_tiptype bellows_cup)
                      (cup_diameter ?d) (gripping_force ?f) (preference ?p))
   (test (>= ?D ?d))
   (test (>= ?f (required-suction-force ?M)))
   =>
   (assert (gripper_selected (for_comp ?A) (name ?n) (rule gripper_vacuum_spherical) (preference ?p))))

;;; ---------------------------------------------------------------- tools: Lakshman and Yatindra 2017 Appendix [1]

(defrule MAIN::tool_selection_7
   "Hexagonal bolt: an open-end wrench of the head size."
   (component (number ?a) (component_type fastener) (type bolt) (head_type hexagonal) (head_size_1 ?f))
   (tool_available (name ?d) (type open_end_wrench) (size_1 ?e) (preference ?p))
   (test (same-size ?f ?e))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_selection_7) (preference ?p))))

(defrule MAIN::tool_selection_8
   "Hexagonal bolt: a socket wrench of the head size."
   (component (number ?a) (component_type fastener) (type bolt) (head_type hexagonal) (head_size_1 ?f))
   (tool_available (name ?d) (type socket_wrench) (size_1 ?e) (preference ?p))
   (test (same-size ?f ?e))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_selection_8) (preference ?p))))

;; The appendix requires the adjustable wrench's size to equal the head; an adjustable wrench
;; opens over a range, so asmplan accepts size_1 <= head <= size_2.
(defrule MAIN::tool_selection_9
   "Hexagonal bolt: an adjustable wrench whose range covers the head."
   (component (number ?a) (component_type fastener) (type bolt) (head_type hexagonal) (head_size_1 ?f))
   (tool_available (name ?d) (type adjustable_wrench) (size_1 ?lo) (size_2 ?hi) (preference ?p))
   (test (and (>= ?f ?lo) (<= ?f ?hi)))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_selection_9) (preference ?p))))

(defrule MAIN::tool_selection_10
   "Hexagonal nut: an open-end wrench of the head size."
   (component (number ?a) (component_type fastener) (type nut) (head_type hexagonal) (head_size_1 ?f))
   (tool_available (name ?d) (type open_end_wrench) (size_1 ?e) (preference ?p))
   (test (same-size ?f ?e))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_selection_10) (preference ?p))))

;;; ---------------------------------------------------------------- tools: asmplan's extension

;; A square (or rectangular plate) nut has two flats a wrench can take, but no hexagon a socket
;; fits: an open-end wrench across its narrow flats.
(defrule MAIN::tool_square_nut_open_end
   "Square nut: an open-end wrench across its narrow flats."
   (component (number ?a) (component_type fastener) (type nut) (head_type square) (head_size_1 ?f))
   (tool_available (name ?d) (type open_end_wrench) (size_1 ?e) (preference ?p))
   (test (same-size ?f ?e))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_square_nut_open_end) (preference ?p))))

;; An adjustable wrench opens to a square nut's narrow flats as it does to a hexagon's.
(defrule MAIN::tool_square_nut_adjustable
   "Square nut: an adjustable wrench whose range covers its narrow flats."
   (component (number ?a) (component_type fastener) (type nut) (head_type square) (head_size_1 ?f))
   (tool_available (name ?d) (type adjustable_wrench) (size_1 ?lo) (size_2 ?hi) (preference ?p))
   (test (and (>= ?f ?lo) (<= ?f ?hi)))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_square_nut_adjustable) (preference ?p))))

(defrule MAIN::tool_nut_socket_wrench
   "Hexagonal nut: a socket wrench of the head size."
   (component (number ?a) (component_type fastener) (type nut) (head_type hexagonal) (head_size_1 ?f))
   (tool_available (name ?d) (type socket_wrench) (size_1 ?e) (preference ?p))
   (test (same-size ?f ?e))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_nut_socket_wrench) (preference ?p))))

(defrule MAIN::tool_nut_adjustable_wrench
   "Hexagonal nut: an adjustable wrench whose range covers the head."
   (component (number ?a) (component_type fastener) (type nut) (head_type hexagonal) (head_size_1 ?f))
   (tool_available (name ?d) (type adjustable_wrench) (size_1 ?lo) (size_2 ?hi) (preference ?p))
   (test (and (>= ?f ?lo) (<= ?f ?hi)))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_nut_adjustable_wrench) (preference ?p))))

;; The paper's data: a slotted screw (head_size_1 0.6, head_size_2 0.4) and a slotted screw
;; driver (size_1 0.6, size_2 0.4): the blade must match both sizes of the slot.
(defrule MAIN::tool_screw_slotted
   "Slotted screw: a slotted screwdriver whose blade matches the slot."
   (component (number ?a) (component_type fastener) (type screw) (head_type slotted) (head_size_1 ?w) (head_size_2 ?t))
   (tool_available (name ?d) (type slotted_screw_driver) (size_1 ?e1) (size_2 ?e2) (preference ?p))
   (test (and (same-size ?w ?e1) (same-size ?t ?e2)))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_screw_slotted) (preference ?p))))

(defrule MAIN::tool_screw_phillips
   "Phillips screw: a Phillips screwdriver of the point size."
   (component (number ?a) (component_type fastener) (type screw) (head_type phillips) (head_size_1 ?f))
   (tool_available (name ?d) (type phillips_screw_driver) (size_1 ?e) (preference ?p))
   (test (same-size ?f ?e))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_screw_phillips) (preference ?p))))

(defrule MAIN::tool_hexagon_socket
   "Hexagon-socket screw or bolt: an Allen key of the socket size."
   (component (number ?a) (component_type fastener) (type screw|bolt) (head_type hexagon_socket) (head_size_1 ?f))
   (tool_available (name ?d) (type allen_key) (size_1 ?e) (preference ?p))
   (test (same-size ?f ?e))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_hexagon_socket) (preference ?p))))

;; A blind-rivet gun takes the rivets whose shank diameter its nose pieces cover.
(defrule MAIN::tool_rivet_gun
   "Rivet: a rivet gun whose nose range covers the shank diameter."
   (component (number ?a) (component_type fastener) (type rivet) (diameter ?D))
   (tool_available (name ?d) (type rivet_gun) (size_1 ?lo) (size_2 ?hi) (preference ?p))
   (test (and (>= ?D ?lo) (<= ?D ?hi)))
   =>
   (assert (tool_selected (for_fastener ?a) (name ?d) (rule tool_rivet_gun) (preference ?p))))

;;; ---------------------------------------------------------------- why a resource does not fit

(deffunction MAIN::vacuum-mismatch (?shape ?mass ?face ?face-name ?gshape ?tip ?cup ?force)
   (bind ?need (required-suction-force ?mass))
   (if (not (suits-shape ?gshape ?shape)) then
      (return (str-cat "made for " ?gshape " parts, the part is " ?shape)))
   (if (and (eq ?tip bellows_cup) (neq ?shape spherical)) then
      (return "a bellows cup is used for spherical parts only"))
   (if (and (eq ?tip suction_cup) (not (member$ ?shape (create$ flat cuboidal)))) then
      (return (str-cat "a flat suction cup needs a flat face; the part is " ?shape)))
   (if (< ?face ?cup) then
      (return (str-cat "cup diameter " ?cup " mm is larger than the part's " ?face-name " " ?face " mm")))
   (if (< ?force ?need) then
      (return (str-cat "holding force " ?force " N is below m*g*S = " ?need " N")))
   "the cup type does not suit the shape")

(deffunction MAIN::gripper-mismatch (?shape ?mass ?grip-size ?size-name ?gshape ?opening ?force)
   (bind ?need (required-force ?mass))
   (if (not (suits-shape ?gshape ?shape)) then
      (return (str-cat "made for " ?gshape " parts, the part is " ?shape)))
   (if (>= ?grip-size ?opening) then
      (return (str-cat "max opening " ?opening " mm is not larger than the part's " ?size-name " " ?grip-size " mm")))
   (if (< ?force ?need) then
      (return (str-cat "gripping force " ?force " N is below m*g/(2*mu) = " ?need " N")))
   "finger count or tip type does not suit the shape")

(defrule MAIN::explain_gripper
   (declare (salience -10))
   (component (number ?A) (component_type functional_part) (mass ?M) (shape ?s) (breadth ?B) (diameter ?D))
   (gripper_available (name ?n) (shape ?gs) (max_opening ?o) (gripping_force ?f) (fingers ?k)
                      (finger_tiptype ?tip) (cup_diameter ?cup))
   (not (gripper_selected (for_comp ?A) (name ?n)))
   =>
   (bind ?round (member$ ?s (create$ cylindrical disc_shaped spherical)))
   (bind ?size (if ?round then ?D else ?B))
   (bind ?size-name (if ?round then "diameter" else "breadth"))
   (assert (rejected (part ?A) (resource ?n)
                     (reason (if (= ?k 0)
                                 then (vacuum-mismatch ?s ?M ?size ?size-name ?gs ?tip ?cup ?f)
                                 else (gripper-mismatch ?s ?M ?size ?size-name ?gs ?o ?f))))))

(deffunction MAIN::tool-drives (?tool ?fastener ?head)
   "Which tool types drive which fasteners: the same pairs as the selection rules above."
   (or (and (member$ ?tool (create$ open_end_wrench socket_wrench adjustable_wrench))
            (member$ ?fastener (create$ bolt nut)) (eq ?head hexagonal))
       (and (member$ ?tool (create$ open_end_wrench adjustable_wrench)) (eq ?fastener nut) (eq ?head square))
       (and (eq ?tool slotted_screw_driver) (eq ?fastener screw) (eq ?head slotted))
       (and (eq ?tool phillips_screw_driver) (eq ?fastener screw) (eq ?head phillips))
       (and (eq ?tool allen_key) (member$ ?fastener (create$ screw bolt)) (eq ?head hexagon_socket))
       (and (eq ?tool rivet_gun) (eq ?fastener rivet))))

(deffunction MAIN::tool-mismatch (?tool ?lo ?hi ?fastener ?head ?head-size ?diameter)
   (if (not (tool-drives ?tool ?fastener ?head)) then
      (return (str-cat "a " ?tool " does not drive a " ?fastener " with a " ?head " head")))
   (if (eq ?tool rivet_gun) then
      (return (str-cat "shank diameter " ?diameter " mm is outside the nose range " ?lo "-" ?hi " mm")))
   (if (eq ?tool adjustable_wrench) then
      (return (str-cat "head size " ?head-size " mm is outside the range " ?lo "-" ?hi " mm")))
   (str-cat "size " ?lo (if (> ?hi 0) then (str-cat "/" ?hi) else "") " mm does not match the head size " ?head-size " mm"))

(defrule MAIN::explain_tool
   (declare (salience -10))
   (component (number ?a) (component_type fastener) (type ?t) (head_type ?h) (head_size_1 ?f) (diameter ?D))
   (tool_available (name ?d) (type ?tt) (size_1 ?lo) (size_2 ?hi))
   (not (tool_selected (for_fastener ?a) (name ?d)))
   =>
   (assert (rejected (part ?a) (resource ?d) (reason (tool-mismatch ?tt ?lo ?hi ?t ?h ?f ?D)))))

(defrule MAIN::explain_missing_data
   (declare (salience -10))
   (component (number ?a) (component_type functional_part) (shape none))
   =>
   (assert (rejected (part ?a) (resource "") (reason "the part has no shape: no gripper rule can match it"))))
