// Depth-only fragment stage of the derived `shadow` variant: depth comes from rasterisation.
void main() {}
