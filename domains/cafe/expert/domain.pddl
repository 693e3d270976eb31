; Cafe, hand-written expert model (the STAMP baseline of the LAMP paper).
; Relation names are lamp_pddl's vocabulary so the same solver runs it; expert.yaml holds the
; hand-coded region (classifier and sampler) of every t1_t2_k with k >= 1:
;   base_can_1     a can on a table in reach in front of the base    base_can_2  the same on the counter
;   base_gripper_1 the arm is tucked                                 base_gripper_2  the arm is in the carry pose
;   base_table_1   the base faces a table side                       base_counter_1  the base faces the counter
;   gripper_can_1  the open hand around a can (side grasp)           gripper_can_2   the hand holds the can
;   table_can_1    the can stands on the table                       counter_can_1   the can stands on the counter
;   t1_t2_0        in none of the pair's regions
;   free_gripper_can_k  region k of the hand has room for a can (free_gripper_can_2: the hand is empty)
; The robot drives tucked (empty) or in the carry pose (holding). A drive takes every other can,
; table and counter out of reach (forall/when); where one stays in reach after all (a neighbour
; of the can driven to), the solver sees it in the refined state and replans from there.
(define (domain cafe_expert)
 (:requirements :strips :typing :conditional-effects)
 (:types base gripper table counter can)
 (:predicates
  (base_can_0 ?b - base ?c - can) (base_can_1 ?b - base ?c - can) (base_can_2 ?b - base ?c - can)
  (base_gripper_0 ?b - base ?g - gripper) (base_gripper_1 ?b - base ?g - gripper) (base_gripper_2 ?b - base ?g - gripper)
  (base_table_0 ?b - base ?t - table) (base_table_1 ?b - base ?t - table)
  (base_counter_0 ?b - base ?k - counter) (base_counter_1 ?b - base ?k - counter)
  (gripper_can_0 ?g - gripper ?c - can) (gripper_can_1 ?g - gripper ?c - can) (gripper_can_2 ?g - gripper ?c - can)
  (table_can_0 ?t - table ?c - can) (table_can_1 ?t - table ?c - can)
  (counter_can_0 ?k - counter ?c - can) (counter_can_1 ?k - counter ?c - can)
  (free_gripper_can_1 ?g - gripper) (free_gripper_can_2 ?g - gripper))

 ; drive, tucked and empty-handed, until a can on a table is in reach
 (:action drive_to_table_can
  :parameters (?b - base ?g - gripper ?c - can ?t - table)
  :precondition (and (base_gripper_1 ?b ?g) (free_gripper_can_2 ?g) (table_can_1 ?t ?c) (base_can_0 ?b ?c))
  :effect (and (base_can_1 ?b ?c) (not (base_can_0 ?b ?c))
   (forall (?o - can) (when (and (base_can_1 ?b ?o) (not (= ?o ?c))) (and (not (base_can_1 ?b ?o)) (base_can_0 ?b ?o))))
   (forall (?o - can) (when (and (base_can_2 ?b ?o) (not (= ?o ?c))) (and (not (base_can_2 ?b ?o)) (base_can_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o) (not (= ?o ?t))) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
   (forall (?o - counter) (when (and (base_counter_1 ?b ?o)) (and (not (base_counter_1 ?b ?o)) (base_counter_0 ?b ?o))))))

 ; drive, tucked and empty-handed, until a can on the counter is in reach, facing a long side of
 ; the counter (from its corners the arm would hit the counter pulling the can in to carry it)
 (:action drive_to_counter_can
  :parameters (?b - base ?g - gripper ?c - can ?k - counter)
  :precondition (and (base_gripper_1 ?b ?g) (free_gripper_can_2 ?g) (counter_can_1 ?k ?c) (base_can_0 ?b ?c))
  :effect (and (base_can_2 ?b ?c) (base_counter_1 ?b ?k) (not (base_can_0 ?b ?c)) (not (base_counter_0 ?b ?k))
   (forall (?o - can) (when (and (base_can_1 ?b ?o) (not (= ?o ?c))) (and (not (base_can_1 ?b ?o)) (base_can_0 ?b ?o))))
   (forall (?o - can) (when (and (base_can_2 ?b ?o) (not (= ?o ?c))) (and (not (base_can_2 ?b ?o)) (base_can_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
   (forall (?o - counter) (when (and (base_counter_1 ?b ?o) (not (= ?o ?k))) (and (not (base_counter_1 ?b ?o)) (base_counter_0 ?b ?o))))))

 ; the open hand goes around a can in reach on a table
 (:action approach_table_can
  :parameters (?b - base ?g - gripper ?c - can)
  :precondition (and (base_can_1 ?b ?c) (gripper_can_0 ?g ?c) (free_gripper_can_1 ?g) (free_gripper_can_2 ?g))
  :effect (and (gripper_can_1 ?g ?c) (base_gripper_0 ?b ?g)
               (not (gripper_can_0 ?g ?c)) (not (free_gripper_can_1 ?g)) (not (base_gripper_1 ?b ?g))))

 ; the open hand goes around a can in reach on the counter
 (:action approach_counter_can
  :parameters (?b - base ?g - gripper ?c - can)
  :precondition (and (base_can_2 ?b ?c) (gripper_can_0 ?g ?c) (free_gripper_can_1 ?g) (free_gripper_can_2 ?g))
  :effect (and (gripper_can_1 ?g ?c) (base_gripper_0 ?b ?g)
               (not (gripper_can_0 ?g ?c)) (not (free_gripper_can_1 ?g)) (not (base_gripper_1 ?b ?g))))

 ; close the hand
 (:action grasp
  :parameters (?g - gripper ?c - can)
  :precondition (and (gripper_can_1 ?g ?c) (free_gripper_can_2 ?g))
  :effect (and (gripper_can_2 ?g ?c) (free_gripper_can_1 ?g)
               (not (gripper_can_1 ?g ?c)) (not (free_gripper_can_2 ?g))))

 ; lift the held can off its table into the carry pose
 (:action carry_from_table
  :parameters (?b - base ?g - gripper ?c - can ?t - table)
  :precondition (and (gripper_can_2 ?g ?c) (table_can_1 ?t ?c) (base_gripper_0 ?b ?g))
  :effect (and (base_gripper_2 ?b ?g) (table_can_0 ?t ?c) (base_can_0 ?b ?c)
               (not (base_gripper_0 ?b ?g)) (not (table_can_1 ?t ?c)) (not (base_can_1 ?b ?c))))

 ; lift the held can off the counter into the carry pose
 (:action carry_from_counter
  :parameters (?b - base ?g - gripper ?c - can ?k - counter)
  :precondition (and (gripper_can_2 ?g ?c) (counter_can_1 ?k ?c) (base_gripper_0 ?b ?g))
  :effect (and (base_gripper_2 ?b ?g) (counter_can_0 ?k ?c) (base_can_0 ?b ?c)
               (not (base_gripper_0 ?b ?g)) (not (counter_can_1 ?k ?c)) (not (base_can_2 ?b ?c))))

 ; drive, carrying a can, to face a table
 (:action drive_to_table
  :parameters (?b - base ?g - gripper ?c - can ?t - table)
  :precondition (and (gripper_can_2 ?g ?c) (base_gripper_2 ?b ?g) (base_table_0 ?b ?t))
  :effect (and (base_table_1 ?b ?t) (not (base_table_0 ?b ?t))
   (forall (?o - can) (when (and (base_can_1 ?b ?o) (not (= ?o ?c))) (and (not (base_can_1 ?b ?o)) (base_can_0 ?b ?o))))
   (forall (?o - can) (when (and (base_can_2 ?b ?o) (not (= ?o ?c))) (and (not (base_can_2 ?b ?o)) (base_can_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o) (not (= ?o ?t))) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
   (forall (?o - counter) (when (and (base_counter_1 ?b ?o)) (and (not (base_counter_1 ?b ?o)) (base_counter_0 ?b ?o))))))

 ; drive, carrying a can, to face the counter
 (:action drive_to_counter
  :parameters (?b - base ?g - gripper ?c - can ?k - counter)
  :precondition (and (gripper_can_2 ?g ?c) (base_gripper_2 ?b ?g) (base_counter_0 ?b ?k))
  :effect (and (base_counter_1 ?b ?k) (not (base_counter_0 ?b ?k))
   (forall (?o - can) (when (and (base_can_1 ?b ?o) (not (= ?o ?c))) (and (not (base_can_1 ?b ?o)) (base_can_0 ?b ?o))))
   (forall (?o - can) (when (and (base_can_2 ?b ?o) (not (= ?o ?c))) (and (not (base_can_2 ?b ?o)) (base_can_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
   (forall (?o - counter) (when (and (base_counter_1 ?b ?o) (not (= ?o ?k))) (and (not (base_counter_1 ?b ?o)) (base_counter_0 ?b ?o))))))

 ; put the held can down on the table the base faces, within reach
 (:action place_on_table
  :parameters (?b - base ?g - gripper ?c - can ?t - table)
  :precondition (and (gripper_can_2 ?g ?c) (base_gripper_2 ?b ?g) (base_table_1 ?b ?t) (table_can_0 ?t ?c))
  :effect (and (table_can_1 ?t ?c) (base_can_1 ?b ?c) (base_gripper_0 ?b ?g)
               (not (table_can_0 ?t ?c)) (not (base_can_0 ?b ?c)) (not (base_gripper_2 ?b ?g))))

 ; put the held can down on the counter the base faces, within reach
 (:action place_on_counter
  :parameters (?b - base ?g - gripper ?c - can ?k - counter)
  :precondition (and (gripper_can_2 ?g ?c) (base_gripper_2 ?b ?g) (base_counter_1 ?b ?k) (counter_can_0 ?k ?c))
  :effect (and (counter_can_1 ?k ?c) (base_can_2 ?b ?c) (base_gripper_0 ?b ?g)
               (not (counter_can_0 ?k ?c)) (not (base_can_0 ?b ?c)) (not (base_gripper_2 ?b ?g))))

 ; open the hand around a can standing on a table
 (:action release_on_table
  :parameters (?g - gripper ?c - can ?t - table)
  :precondition (and (gripper_can_2 ?g ?c) (table_can_1 ?t ?c))
  :effect (and (gripper_can_1 ?g ?c) (free_gripper_can_2 ?g)
               (not (gripper_can_2 ?g ?c)) (not (free_gripper_can_1 ?g))))

 ; open the hand around a can standing on the counter
 (:action release_on_counter
  :parameters (?g - gripper ?c - can ?k - counter)
  :precondition (and (gripper_can_2 ?g ?c) (counter_can_1 ?k ?c))
  :effect (and (gripper_can_1 ?g ?c) (free_gripper_can_2 ?g)
               (not (gripper_can_2 ?g ?c)) (not (free_gripper_can_1 ?g))))

 ; back the open hand out of the released can and tuck the arm
 (:action retreat_and_tuck
  :parameters (?b - base ?g - gripper ?c - can)
  :precondition (and (gripper_can_1 ?g ?c) (free_gripper_can_2 ?g) (base_gripper_0 ?b ?g))
  :effect (and (gripper_can_0 ?g ?c) (free_gripper_can_1 ?g) (base_gripper_1 ?b ?g)
               (not (gripper_can_1 ?g ?c)) (not (base_gripper_0 ?b ?g))))
)
