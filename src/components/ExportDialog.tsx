import { useId, useState } from 'react';
import type { MessageKey } from '../i18n';
import { exportPng, viewSize } from '../scene/view';
import { useStore } from '../state/store';
import {
  EXPORT_SIZES,
  type ExportSizeKey,
  exportFileName,
  exportPixels,
  isExportSizeKey,
  type PixelSize,
} from './exportSizes';
import { exportSvgFigure, figureSize, standaloneSvg } from './svgExport';
import { useT } from './useT';
import './ExportDialog.css';

interface ExportDialogProps {
  readonly dialog: React.RefObject<HTMLDialogElement | null>;
  /** True from showModal() until the dialog's close event. */
  readonly open: boolean;
  readonly onClose: () => void;
}

/** The chapter's own 2D figure (where it has one), or null. */
function figureRoot(): Element | null {
  return document.querySelector('main .figure-slot');
}

interface ShownFigure {
  /** What the PNG is of: the 3D view if it is shown, else the 2D figure's drawings. */
  readonly kind: '3d' | '2d';
  readonly size: PixelSize;
  /** The chapter has 2D drawings (beside its 3D view or alone), which also go to SVG. */
  readonly drawings: boolean;
}

function shownFigure(): ShownFigure | null {
  const root = figureRoot();
  const drawn = root && figureSize(root);
  const view = viewSize();
  if (view) return { kind: '3d', size: view, drawings: !!drawn };
  return drawn ? { kind: '2d', size: drawn, drawings: true } : null;
}

function download(url: string, name: string): void {
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
}

/** The colour the figure is seen on: the nearest background that is not transparent. */
function pageBackground(): string {
  for (let el = figureRoot(); el; el = el.parentElement) {
    const colour = getComputedStyle(el).backgroundColor;
    if (colour && colour !== 'transparent' && !/^rgba\(.*,\s*0\)$/.test(colour)) return colour;
  }
  return getComputedStyle(document.documentElement).backgroundColor;
}

/**
 * Exports the figure: a PNG at a chosen size (two slide sizes, the size shown, twice that),
 * optionally transparent, and, for a 2D figure, a standalone SVG. A native <dialog>; its content
 * measures the figure, so it is rendered only while the dialog is open.
 */
export function ExportDialog({ dialog, open, onClose }: ExportDialogProps) {
  const t = useT();
  const id = useId();
  return (
    <dialog
      ref={dialog}
      className="export-dialog"
      aria-labelledby={`${id}-title`}
      onClose={onClose}
    >
      <h2 id={`${id}-title`}>{t('export.title')}</h2>
      {open && <ExportOptions close={() => dialog.current?.close()} />}
    </dialog>
  );
}

function sizeLabel(key: ExportSizeKey, size: PixelSize, t: ReturnType<typeof useT>): string {
  const pixels = `${size.width} × ${size.height}`;
  if (key === 'current') return t('export.sizeCurrent', { size: pixels });
  if (key === 'double') return t('export.sizeDouble', { size: pixels });
  return t('export.sizeSlide', { size: pixels });
}

function ExportOptions({ close }: { readonly close: () => void }) {
  const t = useT();
  const chapter = useStore((s) => s.chapter);
  const [figure] = useState(shownFigure);
  const [sizeKey, setSizeKey] = useState<ExportSizeKey>('1920x1080');
  // Transparent to begin with where the page is (the link's bg=transparent).
  const [transparent, setTransparent] = useState(() => useStore.getState().transparent);
  const [status, setStatus] = useState<MessageKey | null>(null);

  if (!figure) return <NoFigure close={close} />;
  const size = exportPixels(sizeKey, figure.size);

  const downloadPng = async () => {
    const png =
      figure.kind === '3d'
        ? exportPng(size.width, size.height, transparent)
        : await exportFigurePng(size, transparent);
    if (png) download(png, exportFileName(chapter, 'png', size, transparent));
    else setStatus('export.failed');
  };
  const downloadSvg = () => {
    const root = figureRoot();
    const svg = root && standaloneSvg(root, transparent ? null : pageBackground());
    if (!svg) return setStatus('export.failed');
    const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
    download(url, exportFileName(chapter, 'svg'));
    // Not at once: the download reads the blob after the click returns.
    window.setTimeout(() => URL.revokeObjectURL(url), 60_000);
  };

  return (
    <>
      <label className="toggle">
        {t('export.size')}
        <select
          value={sizeKey}
          onChange={(e) => {
            const value = e.currentTarget.value;
            if (isExportSizeKey(value)) setSizeKey(value);
          }}
        >
          {EXPORT_SIZES.map((key) => (
            <option key={key} value={key}>
              {sizeLabel(key, exportPixels(key, figure.size), t)}
            </option>
          ))}
        </select>
      </label>
      <label className="toggle">
        <input
          type="checkbox"
          checked={transparent}
          onChange={(e) => setTransparent(e.currentTarget.checked)}
        />
        {t('export.transparent')}
      </label>
      <p className="hint">{figure.kind === '3d' ? t('export.hint3d') : t('export.hint2d')}</p>
      {figure.kind === '3d' && figure.drawings && <p className="hint">{t('export.hintSvg')}</p>}
      <div className="button-row wrap">
        <button type="button" onClick={downloadPng}>
          {t('export.png')}
        </button>
        {figure.drawings && (
          <button type="button" onClick={downloadSvg}>
            {t('export.svg')}
          </button>
        )}
        <button type="button" onClick={close}>
          {t('share.close')}
        </button>
      </div>
      <p className="hint" role="status">
        {status && t(status)}
      </p>
    </>
  );
}

async function exportFigurePng(size: PixelSize, transparent: boolean): Promise<string | null> {
  const root = figureRoot();
  if (!root) return null;
  return exportSvgFigure(root, size, transparent ? null : pageBackground()).catch(() => null);
}

function NoFigure({ close }: { readonly close: () => void }) {
  const t = useT();
  return (
    <>
      <p>{t('share.noFigure')}</p>
      <div className="button-row">
        <button type="button" onClick={close}>
          {t('share.close')}
        </button>
      </div>
    </>
  );
}
