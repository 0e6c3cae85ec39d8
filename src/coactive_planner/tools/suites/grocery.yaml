# Suite spec of the grocery-checkout tasks (Baxter, right arm). coactive_make_tasks turns it into
# tasks/grocery/*.yaml (start configurations solved by IK, goals checked); see tasks/README.md.
# Frame: Baxter's base (torso origin, x forward, z up); the floor is at z = -0.93. The checkout counter's top is
# at z = -0.12 (0.81 m above the floor), in front of the robot from x = 0.40 to 1.00.
setting: grocery
robot:
  name: baxter
  arm: right
  urdf: urdf/baxter.urdf
  base: base
  tip: right_gripper
  home: [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]   # Baxter's neutral pose: start configurations stay close to it
lift: 0.02   # start and goal placements hold the object this far above the surface it stands on
grasps:
  # Top grasp: the gripper points down (tool z = -world z) and holds the object by its top, its centre one
  # half-height below the gripper's endpoint.
  top: {rpy: [3.14159265358979, 0, 0], half_height_along: [0, 0, 1]}
held_objects:
  cup_of_water: {type: cup, shape: {type: cylinder, dimensions: [0.04, 0.12]}, attributes: [liquid], grasp: top}
  flower_vase: {type: flower_vase, shape: {type: cylinder, dimensions: [0.05, 0.25]}, attributes: [fragile, liquid], grasp: top}
  egg_carton: {type: egg_carton, shape: {type: box, dimensions: [0.30, 0.11, 0.07]}, attributes: [fragile], grasp: top}
  tomatoes: {type: tomatoes, shape: {type: box, dimensions: [0.16, 0.12, 0.08]}, attributes: [fragile], grasp: top}
  knife: {type: knife, shape: {type: box, dimensions: [0.25, 0.03, 0.02]}, attributes: [sharp], grasp: top}
  heavy_metal_box: {type: heavy_metal_box, shape: {type: box, dimensions: [0.18, 0.14, 0.10]}, attributes: [heavy], grasp: top}
  hot_coffee: {type: hot_coffee, shape: {type: cylinder, dimensions: [0.045, 0.11]}, attributes: [hot, liquid], grasp: top}
  cereal_box: {type: cereal_box, shape: {type: box, dimensions: [0.07, 0.19, 0.27]}, attributes: [], grasp: top}
  bottle: {type: bottle, shape: {type: cylinder, dimensions: [0.035, 0.24]}, attributes: [liquid], grasp: top}
  bowl_of_water: {type: bowl_of_water, shape: {type: cylinder, dimensions: [0.08, 0.07]}, attributes: [liquid], grasp: top}
environments:
  # The cashier stands across the counter; an open laptop (the till) between the pick-up and the bagging area.
  checkout_a:
    objects:
      - {id: counter, type: table, shape: {type: box, dimensions: [0.60, 1.70, 0.81]}, pose: {position: [0.70, -0.25, -0.525]}, table: true}
      - {id: cashier, type: human, shape: {type: cylinder, dimensions: [0.20, 1.70]}, pose: {position: [1.55, -0.30, -0.08]}, human: true}
      - {id: laptop, type: laptop, shape: {type: box, dimensions: [0.24, 0.34, 0.025]}, pose: {position: [0.74, -0.24, -0.1075]}, attributes: [electronic]}
      - {id: laptop_screen, type: laptop, shape: {type: box, dimensions: [0.02, 0.34, 0.22]}, pose: {position: [0.87, -0.24, 0.015]}, attributes: [electronic]}
      - {id: barcode_scanner, type: scanner, shape: {type: box, dimensions: [0.12, 0.12, 0.16]}, pose: {position: [0.50, -0.88, -0.04]}, attributes: [electronic]}
      - {id: card_terminal, type: card_terminal, shape: {type: box, dimensions: [0.10, 0.16, 0.05]}, pose: {position: [0.90, -0.75, -0.095]}, attributes: [electronic]}
      - {id: eggs_on_counter, type: egg_carton, shape: {type: box, dimensions: [0.30, 0.11, 0.07]}, pose: {position: [0.88, 0.06, -0.085]}, attributes: [fragile]}
      - {id: wine_bottle, type: bottle, shape: {type: cylinder, dimensions: [0.04, 0.30]}, pose: {position: [0.90, 0.36, 0.03]}, attributes: [fragile, liquid]}
      - {id: tomato_bag, type: tomatoes, shape: {type: box, dimensions: [0.16, 0.12, 0.07]}, pose: {position: [0.50, 0.42, -0.085]}, attributes: [fragile]}
      - {id: cereal_on_counter, type: cereal_box, shape: {type: box, dimensions: [0.07, 0.19, 0.27]}, pose: {position: [0.93, -0.42, 0.015]}}
  # The planner fixture's layout: checkout_a as it was before the laptop moved back (the planner's tests and
  # benchmarks keep their scene).
  checkout_fixture:
    objects:
      - {id: counter, type: table, shape: {type: box, dimensions: [0.60, 1.70, 0.81]}, pose: {position: [0.70, -0.25, -0.525]}, table: true}
      - {id: cashier, type: human, shape: {type: cylinder, dimensions: [0.20, 1.70]}, pose: {position: [1.25, -0.30, -0.08]}, human: true}
      - {id: laptop, type: laptop, shape: {type: box, dimensions: [0.24, 0.34, 0.025]}, pose: {position: [0.63, -0.24, -0.1075]}, attributes: [electronic]}
      - {id: laptop_screen, type: laptop, shape: {type: box, dimensions: [0.02, 0.34, 0.22]}, pose: {position: [0.76, -0.24, 0.015]}, attributes: [electronic]}
      - {id: barcode_scanner, type: scanner, shape: {type: box, dimensions: [0.12, 0.12, 0.16]}, pose: {position: [0.50, -0.88, -0.04]}, attributes: [electronic]}
      - {id: card_terminal, type: card_terminal, shape: {type: box, dimensions: [0.10, 0.16, 0.05]}, pose: {position: [0.90, -0.75, -0.095]}, attributes: [electronic]}
      - {id: eggs_on_counter, type: egg_carton, shape: {type: box, dimensions: [0.30, 0.11, 0.07]}, pose: {position: [0.88, 0.06, -0.085]}, attributes: [fragile]}
      - {id: wine_bottle, type: bottle, shape: {type: cylinder, dimensions: [0.04, 0.30]}, pose: {position: [0.90, 0.36, 0.03]}, attributes: [fragile, liquid]}
      - {id: tomato_bag, type: tomatoes, shape: {type: box, dimensions: [0.16, 0.12, 0.07]}, pose: {position: [0.50, 0.42, -0.085]}, attributes: [fragile]}
      - {id: cereal_on_counter, type: cereal_box, shape: {type: box, dimensions: [0.07, 0.19, 0.27]}, pose: {position: [0.93, -0.42, 0.015]}}
  # The cashier stands at the counter's right end beside the pick-up area; an egg carton and a glass jar lie
  # between pick-up and bagging, the laptop sits behind the bagging area.
  checkout_b:
    objects:
      - {id: counter, type: table, shape: {type: box, dimensions: [0.60, 1.70, 0.81]}, pose: {position: [0.70, -0.25, -0.525]}, table: true}
      - {id: cashier, type: human, shape: {type: cylinder, dimensions: [0.20, 1.70]}, pose: {position: [0.72, -1.57, -0.08]}, human: true}
      - {id: eggs_on_counter, type: egg_carton, shape: {type: box, dimensions: [0.30, 0.12, 0.07]}, pose: {position: [0.66, -0.25, -0.085]}, attributes: [fragile]}
      - {id: glass_jar, type: jar, shape: {type: cylinder, dimensions: [0.05, 0.16]}, pose: {position: [0.90, -0.12, -0.04]}, attributes: [fragile]}
      - {id: laptop, type: laptop, shape: {type: box, dimensions: [0.22, 0.32, 0.025]}, pose: {position: [0.84, 0.28, -0.1075]}, attributes: [electronic]}
      - {id: laptop_screen, type: laptop, shape: {type: box, dimensions: [0.02, 0.32, 0.21]}, pose: {position: [0.96, 0.28, 0.01]}, attributes: [electronic]}
      - {id: barcode_scanner, type: scanner, shape: {type: box, dimensions: [0.12, 0.12, 0.16]}, pose: {position: [0.50, -0.95, -0.04]}, attributes: [electronic]}
      - {id: card_terminal, type: card_terminal, shape: {type: box, dimensions: [0.10, 0.16, 0.05]}, pose: {position: [0.92, -0.56, -0.095]}, attributes: [electronic]}
      - {id: bread, type: bread, shape: {type: box, dimensions: [0.25, 0.12, 0.10]}, pose: {position: [0.88, -0.86, -0.07]}, attributes: [fragile]}
      - {id: shopping_bag, type: bag, shape: {type: box, dimensions: [0.26, 0.16, 0.20]}, pose: {position: [0.52, 0.30, -0.02]}}
  # The laptop stands sideways with its screen across the counter, a wall between pick-up and bagging; a customer
  # waits across the counter next to the bagging area.
  checkout_c:
    objects:
      - {id: counter, type: table, shape: {type: box, dimensions: [0.60, 1.70, 0.81]}, pose: {position: [0.70, -0.25, -0.525]}, table: true}
      - {id: customer, type: human, shape: {type: cylinder, dimensions: [0.20, 1.70]}, pose: {position: [1.62, 0.10, -0.08]}, human: true}
      - {id: laptop, type: laptop, shape: {type: box, dimensions: [0.34, 0.24, 0.025]}, pose: {position: [0.76, -0.28, -0.1075]}, attributes: [electronic]}
      - {id: laptop_screen, type: laptop, shape: {type: box, dimensions: [0.34, 0.02, 0.20]}, pose: {position: [0.76, -0.15, 0.005]}, attributes: [electronic]}
      - {id: tomato_bag, type: tomatoes, shape: {type: box, dimensions: [0.16, 0.12, 0.07]}, pose: {position: [0.90, -0.62, -0.085]}, attributes: [fragile]}
      - {id: wine_bottle, type: bottle, shape: {type: cylinder, dimensions: [0.04, 0.30]}, pose: {position: [0.96, -0.46, 0.03]}, attributes: [fragile, liquid]}
      - {id: barcode_scanner, type: scanner, shape: {type: box, dimensions: [0.12, 0.12, 0.16]}, pose: {position: [0.50, -0.92, -0.04]}, attributes: [electronic]}
      - {id: shopping_bag, type: bag, shape: {type: box, dimensions: [0.26, 0.16, 0.20]}, pose: {position: [0.52, 0.30, -0.02]}}
      - {id: eggs_on_counter, type: egg_carton, shape: {type: box, dimensions: [0.30, 0.11, 0.07]}, pose: {position: [0.88, 0.08, -0.085]}, attributes: [fragile]}
      - {id: card_terminal, type: card_terminal, shape: {type: box, dimensions: [0.10, 0.16, 0.05]}, pose: {position: [0.90, -0.88, -0.095]}, attributes: [electronic]}
  # Two people: a customer across the counter at the pick-up side and a bagger across at the bagging side; a
  # glass bowl and a pot of hot soup between.
  checkout_d:
    objects:
      - {id: counter, type: table, shape: {type: box, dimensions: [0.60, 1.70, 0.81]}, pose: {position: [0.70, -0.25, -0.525]}, table: true}
      - {id: customer, type: human, shape: {type: cylinder, dimensions: [0.20, 1.70]}, pose: {position: [1.54, -0.58, -0.08]}, human: true}
      - {id: bagger, type: human, shape: {type: cylinder, dimensions: [0.20, 1.70]}, pose: {position: [1.48, 0.50, -0.08]}, human: true}
      - {id: laptop, type: laptop, shape: {type: box, dimensions: [0.22, 0.32, 0.025]}, pose: {position: [0.86, -0.06, -0.1075]}, attributes: [electronic]}
      - {id: laptop_screen, type: laptop, shape: {type: box, dimensions: [0.02, 0.32, 0.21]}, pose: {position: [0.98, -0.06, 0.01]}, attributes: [electronic]}
      - {id: glass_bowl, type: bowl, shape: {type: cylinder, dimensions: [0.09, 0.08]}, pose: {position: [0.58, -0.27, -0.08]}, attributes: [fragile]}
      - {id: hot_soup, type: pot, shape: {type: cylinder, dimensions: [0.07, 0.12]}, pose: {position: [0.90, -0.72, -0.06]}, attributes: [hot, liquid]}
      - {id: barcode_scanner, type: scanner, shape: {type: box, dimensions: [0.12, 0.12, 0.16]}, pose: {position: [0.50, -0.92, -0.04]}, attributes: [electronic]}
      # The shopping bag is an open tote, 0.30 x 0.22 m outside and 0.10 m tall: its floor (what an insert goes
      # into) inside four walls 1 cm thick.
      - {id: shopping_bag, type: bag, shape: {type: box, dimensions: [0.28, 0.20, 0.01]}, pose: {position: [0.52, 0.33, -0.115]}}
      - {id: shopping_bag_wall_near, type: bag, shape: {type: box, dimensions: [0.30, 0.01, 0.10]}, pose: {position: [0.52, 0.225, -0.07]}}
      - {id: shopping_bag_wall_far, type: bag, shape: {type: box, dimensions: [0.30, 0.01, 0.10]}, pose: {position: [0.52, 0.435, -0.07]}}
      - {id: shopping_bag_wall_back, type: bag, shape: {type: box, dimensions: [0.01, 0.20, 0.10]}, pose: {position: [0.375, 0.33, -0.07]}}
      - {id: shopping_bag_wall_front, type: bag, shape: {type: box, dimensions: [0.01, 0.20, 0.10]}, pose: {position: [0.665, 0.33, -0.07]}}
      - {id: flowers, type: flower_vase, shape: {type: cylinder, dimensions: [0.05, 0.30]}, pose: {position: [0.90, 0.28, 0.03]}, attributes: [fragile]}
tasks:
  # The planner fixture (not one of the 16 suite tasks): a cup of water past the laptop, cashier across.
  - name: fixture_checkout
    environment: checkout_fixture
    object: cup_of_water
    category: environment_centric
    activity: pick_place
    start: {on: counter, xy: [0.62, -0.62], yaw: auto}
    goal: {on: counter, xy: [0.58, 0.12], yaw: auto}
    description: "Planner fixture: check out a cup of water from the pick-up area to the bagging area past the open laptop; the cashier stands across the counter."
  - name: g01_vase_checkout_a
    environment: checkout_a
    object: flower_vase
    category: manipulation_centric
    activity: pick_place
    start: {on: counter, xy: [0.60, -0.60], yaw: auto}
    goal: {on: counter, xy: [0.60, 0.14], yaw: auto}
    description: "Move a flower vase with water from the pick-up area to the bagging area; keep it upright."
  - name: g02_eggs_checkout_a
    environment: checkout_a
    object: egg_carton
    category: environment_centric
    activity: pick_place
    start: {on: counter, xy: [0.60, -0.62], yaw: [0, 90, 180, -90]}
    goal: {on: counter, xy: [0.58, 0.14], yaw: [0, 90, 180, -90]}
    description: "Check out an egg carton past the laptop; eggs are fragile: keep the carton low and steady."
  - name: g03_knife_checkout_a
    environment: checkout_a
    object: knife
    category: human_centric
    activity: pick_place
    start: {on: counter, xy: [0.62, -0.60], yaw: [90, -90]}
    goal: {on: counter, xy: [0.58, 0.12], yaw: [90, -90]}
    description: "Check out a santoku knife with the cashier across the counter; keep the blade away from the person."
  - name: g04_cup_checkout_a
    environment: checkout_a
    object: cup_of_water
    category: environment_centric
    activity: pick_place
    start: {on: counter, xy: [0.56, 0.14], yaw: auto}
    goal: {on: counter, xy: [0.66, -0.62], yaw: auto}
    description: "Move a cup of water back from the bagging area to the pick-up area over or around the laptop; liquids should not pass above electronics."
  - name: g05_tomatoes_checkout_b
    environment: checkout_b
    object: tomatoes
    category: manipulation_centric
    activity: pick_place
    start: {on: counter, xy: [0.62, -0.62], yaw: [0, 90, 180, -90]}
    goal: {on: counter, xy: [0.56, 0.10], yaw: [0, 90, 180, -90]}
    description: "Check out a bag of tomatoes; they bruise if dropped or shaken."
  - name: g06_metal_box_checkout_b
    environment: checkout_b
    object: heavy_metal_box
    category: environment_centric
    activity: pick_place
    start: {on: counter, xy: [0.60, -0.62], yaw: [0, 90, 180, -90]}
    goal: {on: counter, xy: [0.58, 0.10], yaw: [0, 90, 180, -90]}
    description: "Move a heavy metal box past the egg carton and the glass jar; heavy items should not pass over fragile ones."
  - name: g07_coffee_checkout_b
    environment: checkout_b
    object: hot_coffee
    category: human_centric
    activity: pick_place
    start: {on: counter, xy: [0.64, -0.66], yaw: auto}
    goal: {on: counter, xy: [0.58, 0.08], yaw: auto}
    description: "Hand a hot coffee from beside the cashier to the bagging area; keep it upright and away from the person."
  - name: g08_cereal_bag_checkout_b
    environment: checkout_b
    object: cereal_box
    category: manipulation_centric
    activity: insert
    start: {on: counter, xy: [0.62, -0.62], yaw: [0, 90, 180, -90]}
    goal: {insert_into: shopping_bag, yaw: [0, 90, 180, -90]}
    description: "Put a cereal box into the shopping bag from above."
  - name: g09_cup_checkout_c
    environment: checkout_c
    object: cup_of_water
    category: environment_centric
    activity: pick_place
    start: {on: counter, xy: [0.62, -0.60], yaw: auto}
    goal: {on: counter, xy: [0.62, 0.12], yaw: auto}
    description: "Move a cup of water across the laptop whose screen stands across the counter; over the screen or around in front of it."
  - name: g10_knife_checkout_c
    environment: checkout_c
    object: knife
    category: human_centric
    activity: pick_place
    start: {on: counter, xy: [0.62, -0.60], yaw: [90, -90]}
    goal: {on: counter, xy: [0.66, 0.14], yaw: [90, -90]}
    description: "Check out a knife towards the customer's side of the counter; keep it away from the customer."
  - name: g11_bottle_bag_checkout_c
    environment: checkout_c
    object: bottle
    category: manipulation_centric
    activity: insert
    start: {on: counter, xy: [0.60, -0.62], yaw: auto}
    goal: {insert_into: shopping_bag, yaw: auto}
    description: "Put a bottle of water into the shopping bag, upright."
  - name: g12_eggs_checkout_c
    environment: checkout_c
    object: egg_carton
    category: environment_centric
    activity: pick_place
    start: {on: counter, xy: [0.60, -0.60], yaw: [0, 90, 180, -90]}
    goal: {on: counter, xy: [0.56, 0.08], yaw: [0, 180]}
    description: "Check out an egg carton past the standing laptop screen; keep it close to the counter."
  - name: g13_bowl_checkout_d
    environment: checkout_d
    object: bowl_of_water
    category: human_centric
    activity: pick_place
    start: {on: counter, xy: [0.62, -0.64], yaw: auto}
    goal: {on: counter, xy: [0.62, 0.14], yaw: auto}
    description: "Move a bowl of water between the customer and the bagger; do not spill it near them."
  - name: g14_tomatoes_bag_checkout_d
    environment: checkout_d
    object: tomatoes
    category: manipulation_centric
    activity: insert
    start: {on: counter, xy: [0.62, -0.62], yaw: [0, 90, 180, -90]}
    goal: {insert_into: shopping_bag, yaw: [0, 90, 180, -90]}
    description: "Put the tomatoes into the shopping bag gently."
  - name: g15_metal_box_checkout_d
    environment: checkout_d
    object: heavy_metal_box
    category: environment_centric
    activity: pick_place
    start: {on: counter, xy: [0.62, -0.64], yaw: [0, 90, 180, -90]}
    goal: {on: counter, xy: [0.62, 0.14], yaw: [0, 90, 180, -90]}
    description: "Move a heavy metal box past the glass bowl; never above it."
  - name: g16_coffee_checkout_d
    environment: checkout_d
    object: hot_coffee
    category: human_centric
    activity: pick_place
    start: {on: counter, xy: [0.64, -0.62], yaw: auto}
    goal: {on: counter, xy: [0.62, 0.12], yaw: auto}
    description: "Move a hot coffee from the customer's side to the bagger's side; keep it upright and away from both."
