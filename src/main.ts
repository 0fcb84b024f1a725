/** Composition root: wires state, sections, scenes and panels into the page. */
document.documentElement.dataset.ready = 'true';
