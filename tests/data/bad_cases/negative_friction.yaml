# expect-key: contact.friction_particle
contact:
  friction_particle: -0.1
