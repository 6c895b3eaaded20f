// Teaching and what-if tools, one module each: parameter study (study.js), compare with a
// pinned baseline (compare.js), the working of a run (working.js), mode animation
// (animation.js) and quick sliders (sliders.js). main.js calls the hooks below.
import { setupStudy } from './study.js';
import { setupCompare } from './compare.js';
import { setupWorking } from './working.js';
import { setupAnimation } from './animation.js';
import { setupSliders } from './sliders.js';

/**
 * ctx: {sf, engine (main run), studyEngine, form, fields, state, preset(), rerender(), liveRun()}.
 * Returns the tools and the hooks main.js calls after a render, a clear and a model load.
 */
export function setupTeach(ctx) {
  const study = setupStudy({ ...ctx, engine: ctx.studyEngine });
  const compare = setupCompare(ctx);
  const working = setupWorking(ctx);
  const anim = setupAnimation(ctx);
  const sliders = setupSliders(ctx);
  return {
    study,
    compare,
    working,
    anim,
    sliders,
    /** The flutter data to plot: the current run's, with the baseline's under it when pinned. */
    flutterData: (f) => compare.flutterData(f),
    animateMode: (n) => anim.animateMode(n),
    syncSliders: () => sliders.sync(),
    /** After an edit: the study's field list shows the values now and drops what no longer applies. */
    modelEdited: () => study.refreshFields({ edited: true }),
    afterRender() {
      compare.afterRender();
      working.afterRender();
      anim.afterRender();
    },
    afterClear() {
      compare.afterClear();
      working.afterClear();
      anim.afterClear();
    },
    modelLoaded() {
      sliders.build();
      study.refreshFields();
    },
  };
}
