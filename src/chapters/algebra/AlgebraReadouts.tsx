import { BasisReadouts } from './BasisReadouts';
import { InverseReadouts } from './InverseReadouts';
import { ProductReadouts } from './ProductReadouts';
import { useAlgebra } from './state';

/** The numbers of the picture shown, and the conjugate, norm and inverse. */
export function AlgebraReadouts() {
  const view = useAlgebra((s) => s.view);
  return (
    <>
      {view === 'product' ? <ProductReadouts /> : <BasisReadouts />}
      <InverseReadouts />
    </>
  );
}
