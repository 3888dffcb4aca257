# yaml-language-server: $schema=../schemas/design_pattern.schema.json
# A container is a cylindrical part with an opening, or a convex and a concave
# deformed plate in occlusion (the outside and the inside seen through the aperture).
format_version: 1
generic_part: container
patterns:
  cylinder:
    realization: cylindrical_part
    prior: 0.51
  convex_concave_pair:
    realization: convex_concave_pair
    prior: 0.34
  # A body whose opening is shut or not seen: a zipped bag, a case (used only where the
  # class does not require an aperture).
  closed_body:
    realization: closed_body
    prior: 0.15
